name: clutter_40_s7_v21
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 40 objects, side grasps only; seed 7, variant 21."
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
    radius: 0.0205
    height: 0.1
    position: [0.41, -0.019, 0.15]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.027, 0.033, 0.098]
    position: [0.4815, -0.0075, 0.149]
    yaw: 0.16
    on: table
    mass: 0.12
    color: [0.2, 0.7, 0.75, 1]
  - name: obj02
    shape: box
    size: [0.031, 0.036, 0.086]
    position: [0.4465, 0.046, 0.143]
    yaw: 1.057
    on: table
    mass: 0.175
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj03
    shape: cylinder
    radius: 0.014
    height: 0.087
    position: [0.383, 0.0475, 0.1435]
    yaw: 1.955
    on: table
    mass: 0.17
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj04
    shape: cylinder
    radius: 0.0165
    height: 0.114
    position: [0.3345, 0.0035, 0.157]
    yaw: 2.852
    on: table
    mass: 0.165
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj05
    shape: cylinder
    radius: 0.013
    height: 0.1
    position: [0.3495, -0.061, 0.15]
    yaw: -2.533185307
    on: table
    mass: 0.175
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj06
    shape: box
    size: [0.026, 0.03, 0.104]
    position: [0.405, -0.094, 0.152]
    yaw: -1.635185307
    on: table
    mass: 0.155
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj07
    shape: cylinder
    radius: 0.014
    height: 0.098
    position: [0.4665, -0.07, 0.149]
    yaw: -0.7381853072
    on: table
    mass: 0.07
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj08
    shape: box
    size: [0.027, 0.04, 0.075]
    position: [0.501, 0.4245, 0.1375]
    yaw: -1.363
    on: table
    mass: 0.06
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj09
    shape: box
    size: [0.035, 0.035, 0.079]
    position: [0.513, -0.437, 0.1395]
    yaw: 2.404
    on: table
    mass: 0.055
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj10
    shape: box
    size: [0.035, 0.039, 0.065]
    position: [0.4305, 0.4355, 0.1325]
    yaw: -1.04
    on: table
    mass: 0.09
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj11
    shape: cylinder
    radius: 0.0165
    height: 0.075
    position: [0.422, -0.4135, 0.1375]
    yaw: -0.406
    on: table
    mass: 0.095
    color: [0.2, 0.45, 0.85, 1]
  - name: obj12
    shape: cylinder
    radius: 0.0155
    height: 0.072
    position: [0.47, 0.458, 0.136]
    yaw: 1.309
    on: table
    mass: 0.155
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj13
    shape: box
    size: [0.037, 0.027, 0.064]
    position: [0.4635, -0.4295, 0.132]
    yaw: -1.868
    on: table
    mass: 0.065
    color: [0.9, 0.55, 0.2, 1]
    features: [small, light]
  - name: obj14
    shape: box
    size: [0.04, 0.026, 0.061]
    position: [0.4175, 0.321, 0.1305]
    yaw: -2.497
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj15
    shape: box
    size: [0.026, 0.039, 0.061]
    position: [0.4725, 0.3095, 0.1305]
    yaw: 2.922
    on: table
    mass: 0.165
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj16
    shape: cylinder
    radius: 0.0125
    height: 0.094
    position: [0.2585, -0.223, 0.147]
    yaw: 2.678
    on: table
    mass: 0.125
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj17
    shape: box
    size: [0.042, 0.03, 0.077]
    position: [0.348, -0.233, 0.1385]
    yaw: -0.355
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj18
    shape: box
    size: [0.026, 0.037, 0.078]
    position: [0.3345, 0.321, 0.139]
    yaw: 2.994
    on: table
    mass: 0.095
    color: [0.6, 0.6, 0.6, 1]
  - name: obj19
    shape: box
    size: [0.042, 0.037, 0.092]
    position: [0.467, -0.199, 0.146]
    yaw: -0.754
    on: table
    mass: 0.055
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj20
    shape: cylinder
    radius: 0.019
    height: 0.113
    position: [0.4165, 0.2185, 0.1565]
    yaw: -3.091
    on: table
    mass: 0.165
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj21
    shape: box
    size: [0.033, 0.036, 0.12]
    position: [0.4805, -0.1315, 0.16]
    yaw: -1.733
    on: table
    mass: 0.175
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj22
    shape: box
    size: [0.031, 0.03, 0.094]
    position: [0.473, -0.31, 0.147]
    yaw: -1.712
    on: table
    mass: 0.155
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj23
    shape: cylinder
    radius: 0.0195
    height: 0.089
    position: [0.358, -0.1615, 0.1445]
    yaw: 2.774
    on: table
    mass: 0.055
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj24
    shape: box
    size: [0.027, 0.04, 0.063]
    position: [0.3785, -0.328, 0.1315]
    yaw: -2.715
    on: table
    mass: 0.1
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj25
    shape: box
    size: [0.029, 0.038, 0.102]
    position: [0.404, -0.208, 0.151]
    yaw: 2.227
    on: table
    mass: 0.155
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj26
    shape: cylinder
    radius: 0.0135
    height: 0.066
    position: [0.439, 0.1055, 0.133]
    yaw: -2.654
    on: table
    mass: 0.075
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj27
    shape: cylinder
    radius: 0.0145
    height: 0.061
    position: [0.423, -0.328, 0.1305]
    yaw: 1.514
    on: table
    mass: 0.11
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj28
    shape: box
    size: [0.03, 0.038, 0.091]
    position: [0.4115, -0.256, 0.1455]
    yaw: -1.525
    on: table
    mass: 0.1
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj29
    shape: cylinder
    radius: 0.017
    height: 0.061
    position: [0.5, 0.0795, 0.1305]
    yaw: -2.481
    on: table
    mass: 0.09
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj30
    shape: cylinder
    radius: 0.0155
    height: 0.107
    position: [0.2955, 0.2765, 0.1535]
    yaw: 1.506
    on: table
    mass: 0.08
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj31
    shape: cylinder
    radius: 0.017
    height: 0.105
    position: [0.3335, -0.2805, 0.1525]
    yaw: 0.149
    on: table
    mass: 0.18
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj32
    shape: cylinder
    radius: 0.02
    height: 0.111
    position: [0.4345, 0.1635, 0.1555]
    yaw: -0.707
    on: table
    mass: 0.07
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj33
    shape: cylinder
    radius: 0.0145
    height: 0.088
    position: [0.4735, -0.252, 0.144]
    yaw: 0.825
    on: table
    mass: 0.125
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj34
    shape: cylinder
    radius: 0.0165
    height: 0.114
    position: [0.501, 0.172, 0.157]
    yaw: 0.651
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj35
    shape: box
    size: [0.033, 0.034, 0.098]
    position: [0.261, -0.2705, 0.149]
    yaw: -1.184
    on: table
    mass: 0.165
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj36
    shape: box
    size: [0.041, 0.04, 0.067]
    position: [0.2455, 0.3275, 0.1335]
    yaw: 1.333
    on: table
    mass: 0.06
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj37
    shape: box
    size: [0.031, 0.031, 0.077]
    position: [0.2915, -0.3295, 0.1385]
    yaw: -1.769
    on: table
    mass: 0.055
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj38
    shape: cylinder
    radius: 0.016
    height: 0.116
    position: [0.251, 0.122, 0.158]
    yaw: 2.223
    on: table
    mass: 0.16
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj39
    shape: box
    size: [0.028, 0.035, 0.083]
    position: [0.4665, 0.223, 0.1415]
    yaw: -0.502
    on: table
    mass: 0.075
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj40
    shape: cylinder
    radius: 0.013
    height: 0.08
    position: [0.379, 0.3375, 0.14]
    yaw: 1.565
    on: table
    mass: 0.115
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
goal:
  - (holding ?arm red)
