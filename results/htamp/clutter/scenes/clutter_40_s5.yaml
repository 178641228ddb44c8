name: clutter_40_s5_v12
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 40 objects, side grasps only; seed 5, variant 12."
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
    height: 0.108
    position: [0.387, -0.008, 0.154]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.035, 0.031, 0.09]
    position: [0.4535, 0.0145, 0.145]
    yaw: 0.325
    on: table
    mass: 0.19
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj02
    shape: box
    size: [0.031, 0.026, 0.095]
    position: [0.4095, 0.054, 0.1475]
    yaw: 1.223
    on: table
    mass: 0.11
    color: [0.15, 0.65, 0.3, 1]
  - name: obj03
    shape: cylinder
    radius: 0.0135
    height: 0.085
    position: [0.3535, 0.0465, 0.1425]
    yaw: 2.12
    on: table
    mass: 0.1
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj04
    shape: cylinder
    radius: 0.0135
    height: 0.093
    position: [0.325, -0.0005, 0.1465]
    yaw: 3.018
    on: table
    mass: 0.065
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj05
    shape: box
    size: [0.03, 0.029, 0.107]
    position: [0.3395, -0.0545, 0.1535]
    yaw: -2.367185307
    on: table
    mass: 0.06
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj06
    shape: box
    size: [0.035, 0.027, 0.089]
    position: [0.394, -0.079, 0.1445]
    yaw: -1.470185307
    on: table
    mass: 0.155
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj07
    shape: cylinder
    radius: 0.0175
    height: 0.103
    position: [0.446, -0.046, 0.1515]
    yaw: -0.5721853072
    on: table
    mass: 0.085
    color: [0.55, 0.35, 0.75, 1]
  - name: obj08
    shape: box
    size: [0.029, 0.031, 0.067]
    position: [0.502, 0.4105, 0.1335]
    yaw: -1.525
    on: table
    mass: 0.1
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj09
    shape: box
    size: [0.041, 0.031, 0.079]
    position: [0.497, -0.4235, 0.1395]
    yaw: -2.953
    on: table
    mass: 0.11
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj10
    shape: box
    size: [0.04, 0.036, 0.061]
    position: [0.456, 0.4295, 0.1305]
    yaw: 1.638
    on: table
    mass: 0.195
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj11
    shape: cylinder
    radius: 0.018
    height: 0.075
    position: [0.4195, -0.4495, 0.1375]
    yaw: -1.242
    on: table
    mass: 0.16
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj12
    shape: box
    size: [0.042, 0.03, 0.071]
    position: [0.5145, 0.4545, 0.1355]
    yaw: 3.105
    on: table
    mass: 0.115
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj13
    shape: box
    size: [0.036, 0.026, 0.075]
    position: [0.4415, -0.41, 0.1375]
    yaw: -0.104
    on: table
    mass: 0.105
    color: [0.6, 0.6, 0.6, 1]
  - name: obj14
    shape: cylinder
    radius: 0.0145
    height: 0.09
    position: [0.435, 0.178, 0.145]
    yaw: 3.065
    on: table
    mass: 0.115
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj15
    shape: box
    size: [0.035, 0.03, 0.061]
    position: [0.3705, -0.2815, 0.1305]
    yaw: -1.476
    on: table
    mass: 0.145
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj16
    shape: box
    size: [0.04, 0.027, 0.107]
    position: [0.253, -0.266, 0.1535]
    yaw: 2.389
    on: table
    mass: 0.08
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj17
    shape: cylinder
    radius: 0.018
    height: 0.082
    position: [0.351, 0.215, 0.141]
    yaw: -2.73
    on: table
    mass: 0.095
    color: [0.2, 0.45, 0.85, 1]
  - name: obj18
    shape: box
    size: [0.031, 0.04, 0.069]
    position: [0.47, -0.2515, 0.1345]
    yaw: 1.954
    on: table
    mass: 0.185
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj19
    shape: box
    size: [0.026, 0.034, 0.111]
    position: [0.473, 0.092, 0.1555]
    yaw: 1.63
    on: table
    mass: 0.185
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj20
    shape: cylinder
    radius: 0.018
    height: 0.091
    position: [0.414, 0.1255, 0.1455]
    yaw: 2.426
    on: table
    mass: 0.09
    color: [0.55, 0.35, 0.75, 1]
  - name: obj21
    shape: box
    size: [0.036, 0.031, 0.1]
    position: [0.3185, 0.2825, 0.15]
    yaw: -2.362
    on: table
    mass: 0.05
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj22
    shape: box
    size: [0.04, 0.036, 0.095]
    position: [0.4645, 0.272, 0.1475]
    yaw: 0.854
    on: table
    mass: 0.07
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj23
    shape: cylinder
    radius: 0.0175
    height: 0.094
    position: [0.491, 0.1735, 0.147]
    yaw: 1.449
    on: table
    mass: 0.125
    color: [0.95, 0.8, 0.15, 1]
  - name: obj24
    shape: cylinder
    radius: 0.021
    height: 0.079
    position: [0.3165, -0.3, 0.1395]
    yaw: -1.819
    on: table
    mass: 0.18
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj25
    shape: box
    size: [0.037, 0.032, 0.078]
    position: [0.3105, 0.338, 0.139]
    yaw: -1.702
    on: table
    mass: 0.09
    color: [0.15, 0.65, 0.3, 1]
  - name: obj26
    shape: cylinder
    radius: 0.016
    height: 0.08
    position: [0.3705, -0.167, 0.14]
    yaw: 0.581
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj27
    shape: box
    size: [0.04, 0.039, 0.11]
    position: [0.4855, -0.133, 0.155]
    yaw: -0.738
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj28
    shape: cylinder
    radius: 0.02
    height: 0.085
    position: [0.4175, 0.2225, 0.1425]
    yaw: -2.647
    on: table
    mass: 0.12
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj29
    shape: box
    size: [0.034, 0.036, 0.104]
    position: [0.4855, -0.325, 0.152]
    yaw: 2.695
    on: table
    mass: 0.19
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj30
    shape: box
    size: [0.041, 0.039, 0.111]
    position: [0.314, -0.2155, 0.1555]
    yaw: 0.441
    on: table
    mass: 0.085
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj31
    shape: box
    size: [0.03, 0.029, 0.064]
    position: [0.3755, -0.2225, 0.132]
    yaw: -2.709
    on: table
    mass: 0.135
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj32
    shape: box
    size: [0.031, 0.03, 0.087]
    position: [0.375, 0.286, 0.1435]
    yaw: -0.107
    on: table
    mass: 0.13
    color: [0.9, 0.55, 0.2, 1]
  - name: obj33
    shape: cylinder
    radius: 0.0165
    height: 0.066
    position: [0.3745, 0.1545, 0.133]
    yaw: 3.015
    on: table
    mass: 0.065
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj34
    shape: cylinder
    radius: 0.0145
    height: 0.112
    position: [0.434, -0.2825, 0.156]
    yaw: -1.129
    on: table
    mass: 0.17
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj35
    shape: box
    size: [0.037, 0.035, 0.086]
    position: [0.498, -0.0325, 0.143]
    yaw: 0.113
    on: table
    mass: 0.09
    color: [0.55, 0.35, 0.75, 1]
  - name: obj36
    shape: cylinder
    radius: 0.0135
    height: 0.095
    position: [0.4185, -0.3455, 0.1475]
    yaw: -2.17
    on: table
    mass: 0.165
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj37
    shape: box
    size: [0.036, 0.03, 0.117]
    position: [0.461, -0.1875, 0.1585]
    yaw: 1.046
    on: table
    mass: 0.085
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj38
    shape: box
    size: [0.039, 0.03, 0.086]
    position: [0.2515, -0.3375, 0.143]
    yaw: -1.601
    on: table
    mass: 0.075
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj39
    shape: cylinder
    radius: 0.016
    height: 0.096
    position: [0.497, 0.314, 0.148]
    yaw: -1.956
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj40
    shape: box
    size: [0.042, 0.039, 0.089]
    position: [0.4465, 0.33, 0.1445]
    yaw: -1.497
    on: table
    mass: 0.08
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
goal:
  - (holding ?arm red)
