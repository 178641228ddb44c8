name: clutter_30_s5_v11
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 5, variant 11."
table:
  center: [0.46, 0]
  size: [0.6, 1]
  top_z: 0.1
  thickness: 0.1
grasps:
  top: false
  side: true
  side_heights: [0.35, 0.5, 0.65]
  cylinder_side_directions: 8
robot:
  left: [-0.4097, -0.7202, 0.8294, 0.8249, -1.4927, -0.7577, -1.0216]
  right: [0.4075, -0.7209, -0.8301, 0.8248, 1.492, -0.7591, 1.0218]
  gripper: [0.02, 0.02]
movable:
  - name: red
    shape: cylinder
    radius: 0.0195
    height: 0.096
    position: [0.395, -0.021, 0.148]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0125
    height: 0.095
    position: [0.4475, 0.0145, 0.1475]
    yaw: 0.592
    on: table
    mass: 0.15
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj02
    shape: box
    size: [0.033, 0.035, 0.093]
    position: [0.4005, 0.0455, 0.1465]
    yaw: 1.49
    on: table
    mass: 0.1
    color: [0.55, 0.35, 0.75, 1]
  - name: obj03
    shape: box
    size: [0.028, 0.025, 0.088]
    position: [0.344, 0.027, 0.144]
    yaw: 2.388
    on: table
    mass: 0.065
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj04
    shape: cylinder
    radius: 0.0145
    height: 0.108
    position: [0.3315, -0.03, 0.154]
    yaw: -2.998185307
    on: table
    mass: 0.165
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj05
    shape: cylinder
    radius: 0.0135
    height: 0.087
    position: [0.363, -0.076, 0.1435]
    yaw: -2.100185307
    on: table
    mass: 0.13
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj06
    shape: cylinder
    radius: 0.0135
    height: 0.098
    position: [0.4195, -0.0845, 0.149]
    yaw: -1.203185307
    on: table
    mass: 0.15
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj07
    shape: box
    size: [0.032, 0.028, 0.099]
    position: [0.4635, -0.0425, 0.1495]
    yaw: -0.3051853072
    on: table
    mass: 0.115
    color: [0.2, 0.45, 0.85, 1]
  - name: obj08
    shape: cylinder
    radius: 0.0145
    height: 0.067
    position: [0.429, 0.418, 0.1335]
    yaw: 0.693
    on: table
    mass: 0.14
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj09
    shape: cylinder
    radius: 0.015
    height: 0.073
    position: [0.4845, -0.4315, 0.1365]
    yaw: 3.016
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj10
    shape: box
    size: [0.035, 0.04, 0.061]
    position: [0.5185, 0.4525, 0.1305]
    yaw: 2.984
    on: table
    mass: 0.11
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj11
    shape: cylinder
    radius: 0.013
    height: 0.079
    position: [0.415, -0.456, 0.1395]
    yaw: 2.293
    on: table
    mass: 0.16
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj12
    shape: box
    size: [0.027, 0.03, 0.061]
    position: [0.472, 0.42, 0.1305]
    yaw: 2.017
    on: table
    mass: 0.095
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj13
    shape: box
    size: [0.039, 0.029, 0.07]
    position: [0.4355, -0.417, 0.135]
    yaw: -0.41
    on: table
    mass: 0.195
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj14
    shape: box
    size: [0.031, 0.032, 0.103]
    position: [0.463, 0.175, 0.1515]
    yaw: -2.752
    on: table
    mass: 0.185
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj15
    shape: box
    size: [0.033, 0.032, 0.085]
    position: [0.2765, -0.3295, 0.1425]
    yaw: -2.671
    on: table
    mass: 0.195
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj16
    shape: box
    size: [0.035, 0.032, 0.106]
    position: [0.334, 0.165, 0.153]
    yaw: 0.08
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
  - name: obj17
    shape: box
    size: [0.04, 0.039, 0.108]
    position: [0.3155, 0.2925, 0.154]
    yaw: -1.805
    on: table
    mass: 0.165
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj18
    shape: cylinder
    radius: 0.015
    height: 0.12
    position: [0.41, 0.108, 0.16]
    yaw: -0.126
    on: table
    mass: 0.13
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj19
    shape: box
    size: [0.031, 0.033, 0.068]
    position: [0.3245, 0.226, 0.134]
    yaw: -2.163
    on: table
    mass: 0.14
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj20
    shape: box
    size: [0.039, 0.029, 0.093]
    position: [0.3765, 0.197, 0.1465]
    yaw: -1.157
    on: table
    mass: 0.1
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj21
    shape: cylinder
    radius: 0.016
    height: 0.119
    position: [0.4115, -0.1745, 0.1595]
    yaw: -0.389
    on: table
    mass: 0.175
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj22
    shape: box
    size: [0.028, 0.03, 0.109]
    position: [0.396, -0.258, 0.1545]
    yaw: 1.226
    on: table
    mass: 0.105
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj23
    shape: cylinder
    radius: 0.0165
    height: 0.098
    position: [0.3775, 0.3095, 0.149]
    yaw: 0.249
    on: table
    mass: 0.12
    color: [0.45, 0.3, 0.2, 1]
  - name: obj24
    shape: box
    size: [0.038, 0.035, 0.085]
    position: [0.4745, -0.226, 0.1425]
    yaw: -1.964
    on: table
    mass: 0.11
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj25
    shape: cylinder
    radius: 0.015
    height: 0.083
    position: [0.3765, -0.211, 0.1415]
    yaw: 2.882
    on: table
    mass: 0.065
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj26
    shape: cylinder
    radius: 0.017
    height: 0.103
    position: [0.4385, -0.33, 0.1515]
    yaw: -0.585
    on: table
    mass: 0.155
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj27
    shape: box
    size: [0.034, 0.028, 0.098]
    position: [0.3615, 0.1055, 0.149]
    yaw: 2.578
    on: table
    mass: 0.15
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj28
    shape: box
    size: [0.028, 0.038, 0.08]
    position: [0.498, 0.107, 0.14]
    yaw: 2.961
    on: table
    mass: 0.125
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj29
    shape: box
    size: [0.041, 0.028, 0.064]
    position: [0.421, 0.2555, 0.132]
    yaw: -1.866
    on: table
    mass: 0.185
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj30
    shape: box
    size: [0.039, 0.028, 0.079]
    position: [0.436, 0.318, 0.1395]
    yaw: 0.893
    on: table
    mass: 0.16
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
