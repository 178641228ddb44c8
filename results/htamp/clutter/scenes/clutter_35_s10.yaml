name: clutter_35_s10_v64
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 10, variant 64."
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
    radius: 0.019
    height: 0.101
    position: [0.389, 0.018, 0.1505]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.035, 0.034, 0.087]
    position: [0.459, 0.052, 0.1435]
    yaw: 0.454
    on: table
    mass: 0.13
    color: [0.45, 0.3, 0.2, 1]
  - name: obj02
    shape: box
    size: [0.031, 0.036, 0.1]
    position: [0.4055, 0.091, 0.15]
    yaw: 1.352
    on: table
    mass: 0.09
    color: [0.2, 0.7, 0.75, 1]
  - name: obj03
    shape: box
    size: [0.026, 0.026, 0.112]
    position: [0.339, 0.08, 0.156]
    yaw: 2.249
    on: table
    mass: 0.06
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj04
    shape: cylinder
    radius: 0.0155
    height: 0.114
    position: [0.309, 0.0175, 0.157]
    yaw: -3.136185307
    on: table
    mass: 0.075
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj05
    shape: box
    size: [0.028, 0.033, 0.094]
    position: [0.339, -0.0455, 0.147]
    yaw: -2.239185307
    on: table
    mass: 0.105
    color: [0.2, 0.45, 0.85, 1]
  - name: obj06
    shape: box
    size: [0.027, 0.034, 0.113]
    position: [0.4065, -0.0575, 0.1565]
    yaw: -1.341185307
    on: table
    mass: 0.175
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj07
    shape: cylinder
    radius: 0.0145
    height: 0.098
    position: [0.4615, -0.0165, 0.149]
    yaw: -0.4431853072
    on: table
    mass: 0.05
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj08
    shape: box
    size: [0.041, 0.025, 0.067]
    position: [0.4145, 0.4275, 0.1335]
    yaw: -1.568
    on: table
    mass: 0.075
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj09
    shape: box
    size: [0.034, 0.033, 0.077]
    position: [0.4355, -0.4315, 0.1385]
    yaw: 0.183
    on: table
    mass: 0.07
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj10
    shape: cylinder
    radius: 0.015
    height: 0.065
    position: [0.5175, 0.412, 0.1325]
    yaw: -0.64
    on: table
    mass: 0.115
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj11
    shape: cylinder
    radius: 0.0185
    height: 0.064
    position: [0.498, -0.446, 0.132]
    yaw: 1.164
    on: table
    mass: 0.11
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj12
    shape: cylinder
    radius: 0.0205
    height: 0.067
    position: [0.4675, 0.4175, 0.1335]
    yaw: -3.037
    on: table
    mass: 0.12
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj13
    shape: cylinder
    radius: 0.015
    height: 0.075
    position: [0.523, -0.41, 0.1375]
    yaw: -0.932
    on: table
    mass: 0.075
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj14
    shape: box
    size: [0.038, 0.041, 0.079]
    position: [0.3865, 0.3255, 0.1395]
    yaw: 1.309
    on: table
    mass: 0.055
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj15
    shape: box
    size: [0.04, 0.034, 0.085]
    position: [0.3605, -0.262, 0.1425]
    yaw: 2.822
    on: table
    mass: 0.15
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj16
    shape: box
    size: [0.033, 0.036, 0.095]
    position: [0.3385, -0.2075, 0.1475]
    yaw: 0.171
    on: table
    mass: 0.2
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj17
    shape: box
    size: [0.028, 0.027, 0.063]
    position: [0.4635, 0.188, 0.1315]
    yaw: -1.548
    on: table
    mass: 0.15
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj18
    shape: box
    size: [0.035, 0.037, 0.064]
    position: [0.4375, -0.329, 0.132]
    yaw: -3.136
    on: table
    mass: 0.14
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj19
    shape: box
    size: [0.041, 0.026, 0.065]
    position: [0.352, -0.3255, 0.1325]
    yaw: -2.566
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj20
    shape: box
    size: [0.039, 0.03, 0.082]
    position: [0.4725, -0.2105, 0.141]
    yaw: 1.84
    on: table
    mass: 0.05
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj21
    shape: cylinder
    radius: 0.0165
    height: 0.083
    position: [0.325, 0.278, 0.1415]
    yaw: -2.132
    on: table
    mass: 0.145
    color: [0.2, 0.7, 0.75, 1]
  - name: obj22
    shape: cylinder
    radius: 0.0135
    height: 0.097
    position: [0.384, -0.1555, 0.1485]
    yaw: 1.791
    on: table
    mass: 0.13
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj23
    shape: box
    size: [0.032, 0.03, 0.111]
    position: [0.3305, 0.224, 0.1555]
    yaw: 1.68
    on: table
    mass: 0.19
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj24
    shape: cylinder
    radius: 0.019
    height: 0.081
    position: [0.456, 0.2405, 0.1405]
    yaw: 1.402
    on: table
    mass: 0.08
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj25
    shape: box
    size: [0.041, 0.038, 0.072]
    position: [0.381, 0.266, 0.136]
    yaw: 2.266
    on: table
    mass: 0.11
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj26
    shape: cylinder
    radius: 0.016
    height: 0.108
    position: [0.4385, -0.146, 0.154]
    yaw: -2.564
    on: table
    mass: 0.09
    color: [0.2, 0.7, 0.75, 1]
  - name: obj27
    shape: box
    size: [0.031, 0.037, 0.108]
    position: [0.2585, -0.282, 0.154]
    yaw: -1.512
    on: table
    mass: 0.085
    color: [0.15, 0.65, 0.3, 1]
  - name: obj28
    shape: cylinder
    radius: 0.0175
    height: 0.094
    position: [0.273, 0.335, 0.147]
    yaw: 1.133
    on: table
    mass: 0.08
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj29
    shape: cylinder
    radius: 0.02
    height: 0.109
    position: [0.44, 0.319, 0.1545]
    yaw: 1.076
    on: table
    mass: 0.155
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj30
    shape: box
    size: [0.025, 0.037, 0.118]
    position: [0.278, -0.336, 0.159]
    yaw: -1.219
    on: table
    mass: 0.175
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj31
    shape: box
    size: [0.031, 0.028, 0.093]
    position: [0.4045, -0.207, 0.1465]
    yaw: -1.755
    on: table
    mass: 0.1
    color: [0.55, 0.35, 0.75, 1]
  - name: obj32
    shape: cylinder
    radius: 0.014
    height: 0.106
    position: [0.488, 0.339, 0.153]
    yaw: 2.418
    on: table
    mass: 0.105
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj33
    shape: cylinder
    radius: 0.017
    height: 0.073
    position: [0.488, -0.136, 0.1365]
    yaw: 2.048
    on: table
    mass: 0.085
    color: [0.45, 0.3, 0.2, 1]
  - name: obj34
    shape: box
    size: [0.029, 0.037, 0.091]
    position: [0.427, -0.2745, 0.1455]
    yaw: -0.777
    on: table
    mass: 0.095
    color: [0.2, 0.45, 0.85, 1]
  - name: obj35
    shape: cylinder
    radius: 0.0135
    height: 0.083
    position: [0.488, -0.2665, 0.1415]
    yaw: -2.064
    on: table
    mass: 0.185
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
goal:
  - (holding ?arm red)
