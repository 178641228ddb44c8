name: clutter_30_s22
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 22."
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
    height: 0.109
    position: [0.4, 0.026, 0.1545]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.036, 0.032, 0.119]
    position: [0.4735, 0.06, 0.1595]
    yaw: 0.433
    on: table
    mass: 0.105
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj02
    shape: box
    size: [0.035, 0.032, 0.087]
    position: [0.418, 0.0995, 0.1435]
    yaw: 1.33
    on: table
    mass: 0.12
    color: [0.45, 0.3, 0.2, 1]
  - name: obj03
    shape: box
    size: [0.026, 0.034, 0.094]
    position: [0.3565, 0.0825, 0.147]
    yaw: 2.228
    on: table
    mass: 0.085
    color: [0.45, 0.3, 0.2, 1]
  - name: obj04
    shape: cylinder
    radius: 0.0135
    height: 0.103
    position: [0.327, 0.027, 0.1515]
    yaw: 3.126
    on: table
    mass: 0.17
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj05
    shape: box
    size: [0.036, 0.029, 0.119]
    position: [0.353, -0.0315, 0.1595]
    yaw: -2.260185307
    on: table
    mass: 0.085
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj06
    shape: cylinder
    radius: 0.014
    height: 0.105
    position: [0.4145, -0.0435, 0.1525]
    yaw: -1.362185307
    on: table
    mass: 0.17
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj07
    shape: box
    size: [0.025, 0.03, 0.103]
    position: [0.4625, -0.0055, 0.1515]
    yaw: -0.4651853072
    on: table
    mass: 0.145
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj08
    shape: cylinder
    radius: 0.02
    height: 0.069
    position: [0.511, 0.4425, 0.1345]
    yaw: -2.926
    on: table
    mass: 0.105
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj09
    shape: cylinder
    radius: 0.013
    height: 0.074
    position: [0.4175, -0.4465, 0.137]
    yaw: 1.197
    on: table
    mass: 0.195
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.0185
    height: 0.067
    position: [0.462, 0.446, 0.1335]
    yaw: 2.113
    on: table
    mass: 0.065
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj11
    shape: cylinder
    radius: 0.0195
    height: 0.076
    position: [0.4625, -0.426, 0.138]
    yaw: 2.108
    on: table
    mass: 0.1
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj12
    shape: box
    size: [0.032, 0.034, 0.074]
    position: [0.4205, 0.4165, 0.137]
    yaw: -1.402
    on: table
    mass: 0.09
    color: [0.15, 0.65, 0.3, 1]
  - name: obj13
    shape: box
    size: [0.027, 0.035, 0.078]
    position: [0.5105, -0.4185, 0.139]
    yaw: -1.42
    on: table
    mass: 0.19
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj14
    shape: cylinder
    radius: 0.016
    height: 0.11
    position: [0.379, -0.125, 0.155]
    yaw: 2.692
    on: table
    mass: 0.055
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj15
    shape: cylinder
    radius: 0.0155
    height: 0.071
    position: [0.4135, 0.207, 0.1355]
    yaw: 2.71
    on: table
    mass: 0.12
    color: [0.6, 0.6, 0.6, 1]
  - name: obj16
    shape: box
    size: [0.04, 0.039, 0.12]
    position: [0.469, 0.1465, 0.16]
    yaw: 1.284
    on: table
    mass: 0.135
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj17
    shape: cylinder
    radius: 0.015
    height: 0.082
    position: [0.361, 0.2075, 0.141]
    yaw: 1.964
    on: table
    mass: 0.185
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj18
    shape: cylinder
    radius: 0.0175
    height: 0.075
    position: [0.421, -0.2605, 0.1375]
    yaw: -1.419
    on: table
    mass: 0.14
    color: [0.15, 0.65, 0.3, 1]
  - name: obj19
    shape: cylinder
    radius: 0.016
    height: 0.075
    position: [0.5035, -0.12, 0.1375]
    yaw: 3.036
    on: table
    mass: 0.07
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj20
    shape: cylinder
    radius: 0.017
    height: 0.073
    position: [0.4805, -0.1815, 0.1365]
    yaw: 0.548
    on: table
    mass: 0.11
    color: [0.55, 0.35, 0.75, 1]
  - name: obj21
    shape: cylinder
    radius: 0.015
    height: 0.104
    position: [0.383, -0.22, 0.152]
    yaw: -2.645
    on: table
    mass: 0.085
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj22
    shape: cylinder
    radius: 0.013
    height: 0.064
    position: [0.328, -0.25, 0.132]
    yaw: -0.298
    on: table
    mass: 0.065
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj23
    shape: cylinder
    radius: 0.016
    height: 0.085
    position: [0.4285, 0.2885, 0.1425]
    yaw: -2.077
    on: table
    mass: 0.15
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj24
    shape: box
    size: [0.029, 0.028, 0.1]
    position: [0.398, -0.331, 0.15]
    yaw: -3.01
    on: table
    mass: 0.195
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj25
    shape: cylinder
    radius: 0.0125
    height: 0.066
    position: [0.3055, 0.314, 0.133]
    yaw: 1.821
    on: table
    mass: 0.1
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj26
    shape: cylinder
    radius: 0.014
    height: 0.091
    position: [0.3425, 0.249, 0.1455]
    yaw: 0.728
    on: table
    mass: 0.095
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj27
    shape: cylinder
    radius: 0.02
    height: 0.118
    position: [0.4795, 0.331, 0.159]
    yaw: 1.301
    on: table
    mass: 0.15
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj28
    shape: box
    size: [0.026, 0.037, 0.071]
    position: [0.468, 0.214, 0.1355]
    yaw: -1.124
    on: table
    mass: 0.07
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj29
    shape: box
    size: [0.026, 0.032, 0.072]
    position: [0.372, 0.335, 0.136]
    yaw: -0.745
    on: table
    mass: 0.055
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj30
    shape: box
    size: [0.037, 0.041, 0.101]
    position: [0.433, -0.094, 0.1505]
    yaw: 0.622
    on: table
    mass: 0.11
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
goal:
  - (holding ?arm red)
