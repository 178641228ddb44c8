name: clutter_25_s7_v10
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 7, variant 10."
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
    radius: 0.02
    height: 0.109
    position: [0.395, 0.028, 0.1545]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.025, 0.035, 0.118]
    position: [0.4525, 0.066, 0.159]
    yaw: 0.582
    on: table
    mass: 0.09
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj02
    shape: cylinder
    radius: 0.014
    height: 0.101
    position: [0.4015, 0.1015, 0.1505]
    yaw: 1.48
    on: table
    mass: 0.165
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj03
    shape: cylinder
    radius: 0.013
    height: 0.114
    position: [0.344, 0.0765, 0.157]
    yaw: 2.377
    on: table
    mass: 0.185
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj04
    shape: box
    size: [0.034, 0.026, 0.101]
    position: [0.3165, 0.0175, 0.1505]
    yaw: -3.008185307
    on: table
    mass: 0.155
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj05
    shape: box
    size: [0.026, 0.036, 0.096]
    position: [0.3565, -0.036, 0.148]
    yaw: -2.110185307
    on: table
    mass: 0.19
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj06
    shape: box
    size: [0.035, 0.028, 0.088]
    position: [0.421, -0.041, 0.144]
    yaw: -1.213185307
    on: table
    mass: 0.14
    color: [0.55, 0.35, 0.75, 1]
  - name: obj07
    shape: box
    size: [0.026, 0.032, 0.114]
    position: [0.4645, 0.0055, 0.157]
    yaw: -0.3151853072
    on: table
    mass: 0.165
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj08
    shape: box
    size: [0.042, 0.03, 0.076]
    position: [0.471, 0.43, 0.138]
    yaw: 2.727
    on: table
    mass: 0.19
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj09
    shape: box
    size: [0.028, 0.034, 0.063]
    position: [0.4485, -0.4385, 0.1315]
    yaw: -2.964
    on: table
    mass: 0.195
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj10
    shape: box
    size: [0.036, 0.033, 0.078]
    position: [0.418, 0.4285, 0.139]
    yaw: -1.506
    on: table
    mass: 0.1
    color: [0.2, 0.45, 0.85, 1]
  - name: obj11
    shape: box
    size: [0.04, 0.039, 0.063]
    position: [0.4945, -0.4275, 0.1315]
    yaw: -2.84
    on: table
    mass: 0.19
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj12
    shape: cylinder
    radius: 0.019
    height: 0.085
    position: [0.42, -0.2105, 0.1425]
    yaw: 0.18
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj13
    shape: box
    size: [0.029, 0.038, 0.11]
    position: [0.3855, 0.1805, 0.155]
    yaw: 0.31
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj14
    shape: box
    size: [0.039, 0.025, 0.068]
    position: [0.482, -0.1755, 0.134]
    yaw: 2.319
    on: table
    mass: 0.095
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj15
    shape: box
    size: [0.032, 0.032, 0.079]
    position: [0.3985, -0.336, 0.1395]
    yaw: -1.773
    on: table
    mass: 0.2
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj16
    shape: cylinder
    radius: 0.0125
    height: 0.072
    position: [0.4725, -0.239, 0.136]
    yaw: -0.804
    on: table
    mass: 0.06
    color: [0.9, 0.55, 0.2, 1]
    features: [small, light]
  - name: obj17
    shape: box
    size: [0.026, 0.031, 0.106]
    position: [0.2875, -0.3185, 0.153]
    yaw: 0.347
    on: table
    mass: 0.155
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj18
    shape: box
    size: [0.035, 0.035, 0.083]
    position: [0.3545, 0.2315, 0.1415]
    yaw: 0.321
    on: table
    mass: 0.195
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj19
    shape: box
    size: [0.032, 0.039, 0.104]
    position: [0.4505, -0.3185, 0.152]
    yaw: 0.183
    on: table
    mass: 0.06
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj20
    shape: cylinder
    radius: 0.0175
    height: 0.069
    position: [0.384, -0.246, 0.1345]
    yaw: -2.117
    on: table
    mass: 0.08
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj21
    shape: box
    size: [0.029, 0.038, 0.066]
    position: [0.4435, -0.1435, 0.133]
    yaw: 2.093
    on: table
    mass: 0.185
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj22
    shape: box
    size: [0.033, 0.031, 0.09]
    position: [0.2855, 0.254, 0.145]
    yaw: 0.008
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
  - name: obj23
    shape: cylinder
    radius: 0.0195
    height: 0.101
    position: [0.4755, 0.2195, 0.1505]
    yaw: -1.086
    on: table
    mass: 0.095
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj24
    shape: box
    size: [0.04, 0.025, 0.072]
    position: [0.439, 0.3045, 0.136]
    yaw: 0.085
    on: table
    mass: 0.19
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj25
    shape: cylinder
    radius: 0.015
    height: 0.09
    position: [0.2465, -0.0795, 0.145]
    yaw: -1.82
    on: table
    mass: 0.18
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
goal:
  - (holding ?arm red)
