name: clutter_40_s12_v19
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 40 objects, side grasps only; seed 12, variant 19."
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
    height: 0.102
    position: [0.404, -0.012, 0.151]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.034, 0.03, 0.091]
    position: [0.4695, 0.02, 0.1455]
    yaw: 0.453
    on: table
    mass: 0.1
    color: [0.9, 0.55, 0.2, 1]
  - name: obj02
    shape: box
    size: [0.032, 0.03, 0.104]
    position: [0.419, 0.0555, 0.152]
    yaw: 1.351
    on: table
    mass: 0.065
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj03
    shape: box
    size: [0.027, 0.028, 0.114]
    position: [0.361, 0.0415, 0.157]
    yaw: 2.249
    on: table
    mass: 0.1
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj04
    shape: cylinder
    radius: 0.016
    height: 0.104
    position: [0.3335, -0.0125, 0.152]
    yaw: -3.137185307
    on: table
    mass: 0.195
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj05
    shape: cylinder
    radius: 0.015
    height: 0.112
    position: [0.359, -0.069, 0.156]
    yaw: -2.239185307
    on: table
    mass: 0.11
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj06
    shape: cylinder
    radius: 0.0165
    height: 0.102
    position: [0.42, -0.0805, 0.151]
    yaw: -1.342185307
    on: table
    mass: 0.055
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj07
    shape: cylinder
    radius: 0.0135
    height: 0.118
    position: [0.4665, -0.042, 0.159]
    yaw: -0.4441853072
    on: table
    mass: 0.175
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj08
    shape: cylinder
    radius: 0.0145
    height: 0.071
    position: [0.4245, 0.4225, 0.1355]
    yaw: 0.692
    on: table
    mass: 0.145
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj09
    shape: cylinder
    radius: 0.015
    height: 0.063
    position: [0.518, -0.4375, 0.1315]
    yaw: -1.697
    on: table
    mass: 0.075
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj10
    shape: cylinder
    radius: 0.0155
    height: 0.066
    position: [0.5025, 0.416, 0.133]
    yaw: -0.023
    on: table
    mass: 0.19
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj11
    shape: cylinder
    radius: 0.015
    height: 0.066
    position: [0.4715, -0.4265, 0.133]
    yaw: 0.518
    on: table
    mass: 0.055
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj12
    shape: box
    size: [0.038, 0.031, 0.075]
    position: [0.4805, 0.457, 0.1375]
    yaw: -3.014
    on: table
    mass: 0.195
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj13
    shape: box
    size: [0.026, 0.028, 0.071]
    position: [0.4225, -0.4265, 0.1355]
    yaw: -1.962
    on: table
    mass: 0.105
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj14
    shape: cylinder
    radius: 0.0155
    height: 0.082
    position: [0.3685, -0.245, 0.141]
    yaw: 1.859
    on: table
    mass: 0.18
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj15
    shape: box
    size: [0.042, 0.031, 0.08]
    position: [0.265, -0.318, 0.14]
    yaw: -2.985
    on: table
    mass: 0.19
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj16
    shape: cylinder
    radius: 0.018
    height: 0.069
    position: [0.441, -0.1355, 0.1345]
    yaw: -0.591
    on: table
    mass: 0.085
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj17
    shape: box
    size: [0.036, 0.026, 0.06]
    position: [0.415, -0.25, 0.13]
    yaw: -1.166
    on: table
    mass: 0.135
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj18
    shape: cylinder
    radius: 0.02
    height: 0.116
    position: [0.435, 0.155, 0.158]
    yaw: 1.106
    on: table
    mass: 0.165
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj19
    shape: cylinder
    radius: 0.013
    height: 0.093
    position: [0.3865, 0.153, 0.1465]
    yaw: -0.113
    on: table
    mass: 0.115
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj20
    shape: cylinder
    radius: 0.018
    height: 0.113
    position: [0.485, -0.229, 0.1565]
    yaw: 1.887
    on: table
    mass: 0.12
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj21
    shape: cylinder
    radius: 0.015
    height: 0.079
    position: [0.327, -0.3285, 0.1395]
    yaw: -1.304
    on: table
    mass: 0.165
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj22
    shape: box
    size: [0.038, 0.031, 0.074]
    position: [0.4945, 0.259, 0.137]
    yaw: 1.038
    on: table
    mass: 0.165
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj23
    shape: box
    size: [0.038, 0.026, 0.102]
    position: [0.3195, 0.2835, 0.151]
    yaw: 2.167
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj24
    shape: cylinder
    radius: 0.018
    height: 0.116
    position: [0.4605, 0.089, 0.158]
    yaw: -1.782
    on: table
    mass: 0.15
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj25
    shape: box
    size: [0.034, 0.03, 0.072]
    position: [0.375, 0.2225, 0.136]
    yaw: 0.473
    on: table
    mass: 0.095
    color: [0.15, 0.65, 0.3, 1]
  - name: obj26
    shape: cylinder
    radius: 0.016
    height: 0.081
    position: [0.4885, 0.3145, 0.1405]
    yaw: 1.823
    on: table
    mass: 0.125
    color: [0.15, 0.65, 0.3, 1]
  - name: obj27
    shape: box
    size: [0.03, 0.025, 0.067]
    position: [0.255, 0.2965, 0.1335]
    yaw: 0.128
    on: table
    mass: 0.15
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj28
    shape: cylinder
    radius: 0.02
    height: 0.079
    position: [0.4055, 0.3295, 0.1395]
    yaw: -2.558
    on: table
    mass: 0.18
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj29
    shape: cylinder
    radius: 0.016
    height: 0.094
    position: [0.375, -0.327, 0.147]
    yaw: 1.766
    on: table
    mass: 0.185
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj30
    shape: cylinder
    radius: 0.015
    height: 0.076
    position: [0.317, 0.2195, 0.138]
    yaw: 2.403
    on: table
    mass: 0.08
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj31
    shape: cylinder
    radius: 0.02
    height: 0.081
    position: [0.317, -0.2675, 0.1405]
    yaw: 0.292
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj32
    shape: cylinder
    radius: 0.0185
    height: 0.092
    position: [0.4805, -0.1015, 0.146]
    yaw: -2.455
    on: table
    mass: 0.125
    color: [0.45, 0.3, 0.2, 1]
  - name: obj33
    shape: box
    size: [0.026, 0.039, 0.065]
    position: [0.3925, -0.1695, 0.1325]
    yaw: -0.76
    on: table
    mass: 0.165
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj34
    shape: cylinder
    radius: 0.0145
    height: 0.079
    position: [0.475, -0.281, 0.1395]
    yaw: 1.226
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj35
    shape: box
    size: [0.041, 0.034, 0.112]
    position: [0.439, -0.3165, 0.156]
    yaw: 1.321
    on: table
    mass: 0.08
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj36
    shape: box
    size: [0.028, 0.026, 0.118]
    position: [0.455, 0.2215, 0.159]
    yaw: 1.51
    on: table
    mass: 0.2
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj37
    shape: cylinder
    radius: 0.016
    height: 0.083
    position: [0.446, -0.184, 0.1415]
    yaw: 0.962
    on: table
    mass: 0.05
    color: [0.2, 0.45, 0.85, 1]
    features: [light]
  - name: obj38
    shape: box
    size: [0.042, 0.035, 0.067]
    position: [0.4395, 0.272, 0.1335]
    yaw: 2.93
    on: table
    mass: 0.18
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj39
    shape: cylinder
    radius: 0.0145
    height: 0.099
    position: [0.407, 0.102, 0.1495]
    yaw: 1.821
    on: table
    mass: 0.09
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj40
    shape: box
    size: [0.037, 0.029, 0.07]
    position: [0.3355, 0.3325, 0.135]
    yaw: -0.146
    on: table
    mass: 0.115
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
goal:
  - (holding ?arm red)
