name: clutter_40_s2_v53
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 40 objects, side grasps only; seed 2, variant 53."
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
    radius: 0.0185
    height: 0.109
    position: [0.385, -0.017, 0.1545]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.036, 0.026, 0.095]
    position: [0.433, 0.036, 0.1475]
    yaw: 0.833
    on: table
    mass: 0.105
    color: [0.9, 0.55, 0.2, 1]
  - name: obj02
    shape: box
    size: [0.034, 0.03, 0.105]
    position: [0.374, 0.052, 0.1525]
    yaw: 1.73
    on: table
    mass: 0.1
    color: [0.6, 0.6, 0.6, 1]
  - name: obj03
    shape: cylinder
    radius: 0.0125
    height: 0.112
    position: [0.3245, 0.017, 0.156]
    yaw: 2.628
    on: table
    mass: 0.2
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj04
    shape: cylinder
    radius: 0.0175
    height: 0.114
    position: [0.32, -0.0435, 0.157]
    yaw: -2.758185307
    on: table
    mass: 0.095
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj05
    shape: cylinder
    radius: 0.013
    height: 0.113
    position: [0.366, -0.08, 0.1565]
    yaw: -1.860185307
    on: table
    mass: 0.085
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj06
    shape: box
    size: [0.03, 0.027, 0.104]
    position: [0.4245, -0.0735, 0.152]
    yaw: -0.9621853072
    on: table
    mass: 0.07
    color: [0.9, 0.55, 0.2, 1]
    features: [small, light]
  - name: obj07
    shape: cylinder
    radius: 0.017
    height: 0.092
    position: [0.455, -0.0215, 0.146]
    yaw: -0.06518530718
    on: table
    mass: 0.135
    color: [0.6, 0.6, 0.6, 1]
  - name: obj08
    shape: cylinder
    radius: 0.018
    height: 0.069
    position: [0.421, 0.4525, 0.1345]
    yaw: -2.388
    on: table
    mass: 0.185
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj09
    shape: cylinder
    radius: 0.016
    height: 0.079
    position: [0.515, -0.4375, 0.1395]
    yaw: -2.663
    on: table
    mass: 0.1
    color: [0.6, 0.6, 0.6, 1]
  - name: obj10
    shape: cylinder
    radius: 0.019
    height: 0.073
    position: [0.47, 0.4505, 0.1365]
    yaw: -2.695
    on: table
    mass: 0.1
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj11
    shape: box
    size: [0.036, 0.028, 0.068]
    position: [0.4625, -0.4375, 0.134]
    yaw: 0.653
    on: table
    mass: 0.09
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj12
    shape: box
    size: [0.035, 0.028, 0.075]
    position: [0.513, 0.4315, 0.1375]
    yaw: 1.539
    on: table
    mass: 0.11
    color: [0.15, 0.65, 0.3, 1]
  - name: obj13
    shape: box
    size: [0.033, 0.026, 0.069]
    position: [0.42, -0.4175, 0.1345]
    yaw: -1.872
    on: table
    mass: 0.135
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj14
    shape: box
    size: [0.035, 0.037, 0.075]
    position: [0.476, 0.2815, 0.1375]
    yaw: 0.255
    on: table
    mass: 0.085
    color: [0.95, 0.8, 0.15, 1]
  - name: obj15
    shape: cylinder
    radius: 0.019
    height: 0.091
    position: [0.458, 0.1675, 0.1455]
    yaw: -0.177
    on: table
    mass: 0.145
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj16
    shape: cylinder
    radius: 0.019
    height: 0.095
    position: [0.4385, -0.129, 0.1475]
    yaw: -1.718
    on: table
    mass: 0.18
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj17
    shape: cylinder
    radius: 0.018
    height: 0.092
    position: [0.3055, 0.303, 0.146]
    yaw: 1.298
    on: table
    mass: 0.16
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj18
    shape: box
    size: [0.03, 0.03, 0.079]
    position: [0.483, 0.216, 0.1395]
    yaw: -2.47
    on: table
    mass: 0.115
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj19
    shape: box
    size: [0.028, 0.038, 0.108]
    position: [0.412, -0.216, 0.154]
    yaw: 2.962
    on: table
    mass: 0.175
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj20
    shape: box
    size: [0.026, 0.038, 0.1]
    position: [0.5005, -0.2845, 0.15]
    yaw: 1.543
    on: table
    mass: 0.195
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj21
    shape: cylinder
    radius: 0.02
    height: 0.069
    position: [0.2465, 0.2915, 0.1345]
    yaw: 2.911
    on: table
    mass: 0.145
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj22
    shape: box
    size: [0.03, 0.033, 0.108]
    position: [0.466, 0.1005, 0.154]
    yaw: -0.172
    on: table
    mass: 0.105
    color: [0.55, 0.35, 0.75, 1]
  - name: obj23
    shape: cylinder
    radius: 0.0185
    height: 0.088
    position: [0.48, -0.1745, 0.144]
    yaw: 0.923
    on: table
    mass: 0.12
    color: [0.6, 0.6, 0.6, 1]
  - name: obj24
    shape: box
    size: [0.036, 0.037, 0.064]
    position: [0.255, 0.203, 0.132]
    yaw: 2.464
    on: table
    mass: 0.055
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj25
    shape: cylinder
    radius: 0.0175
    height: 0.068
    position: [0.273, -0.146, 0.134]
    yaw: 2.288
    on: table
    mass: 0.05
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj26
    shape: cylinder
    radius: 0.0185
    height: 0.1
    position: [0.289, -0.329, 0.15]
    yaw: 0.261
    on: table
    mass: 0.07
    color: [0.2, 0.45, 0.85, 1]
    features: [light]
  - name: obj27
    shape: box
    size: [0.04, 0.04, 0.103]
    position: [0.4145, -0.276, 0.1515]
    yaw: -0.918
    on: table
    mass: 0.2
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj28
    shape: box
    size: [0.033, 0.04, 0.105]
    position: [0.415, 0.305, 0.1525]
    yaw: -2.335
    on: table
    mass: 0.06
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj29
    shape: box
    size: [0.032, 0.029, 0.118]
    position: [0.2455, -0.206, 0.159]
    yaw: -2.833
    on: table
    mass: 0.12
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj30
    shape: cylinder
    radius: 0.015
    height: 0.07
    position: [0.4725, 0.3385, 0.135]
    yaw: 1.838
    on: table
    mass: 0.13
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj31
    shape: box
    size: [0.034, 0.032, 0.103]
    position: [0.4615, -0.222, 0.1515]
    yaw: -0.036
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj32
    shape: box
    size: [0.035, 0.042, 0.08]
    position: [0.4285, 0.2395, 0.14]
    yaw: 0.704
    on: table
    mass: 0.1
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj33
    shape: box
    size: [0.039, 0.031, 0.098]
    position: [0.4955, 0.0205, 0.149]
    yaw: 0.872
    on: table
    mass: 0.105
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj34
    shape: cylinder
    radius: 0.0185
    height: 0.104
    position: [0.4455, -0.3405, 0.152]
    yaw: -0.915
    on: table
    mass: 0.15
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj35
    shape: box
    size: [0.037, 0.03, 0.088]
    position: [0.4895, -0.0665, 0.144]
    yaw: -2.653
    on: table
    mass: 0.06
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj36
    shape: box
    size: [0.026, 0.028, 0.069]
    position: [0.341, 0.3415, 0.1345]
    yaw: -1.038
    on: table
    mass: 0.125
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj37
    shape: cylinder
    radius: 0.0135
    height: 0.11
    position: [0.5005, 0.1755, 0.155]
    yaw: 1.239
    on: table
    mass: 0.11
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj38
    shape: box
    size: [0.041, 0.031, 0.099]
    position: [0.29, 0.138, 0.1495]
    yaw: 1.712
    on: table
    mass: 0.12
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj39
    shape: box
    size: [0.037, 0.041, 0.102]
    position: [0.3395, -0.3315, 0.151]
    yaw: -0.055
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj40
    shape: cylinder
    radius: 0.0145
    height: 0.077
    position: [0.362, 0.304, 0.1385]
    yaw: -2.64
    on: table
    mass: 0.145
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
goal:
  - (holding ?arm red)
