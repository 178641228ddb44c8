name: clutter_40_s13_v14
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 40 objects, side grasps only; seed 13, variant 14."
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
    radius: 0.018
    height: 0.098
    position: [0.384, -0.017, 0.149]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0165
    height: 0.1
    position: [0.4455, 0.02, 0.15]
    yaw: 0.539
    on: table
    mass: 0.07
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj02
    shape: box
    size: [0.035, 0.034, 0.116]
    position: [0.3935, 0.055, 0.158]
    yaw: 1.436
    on: table
    mass: 0.185
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj03
    shape: box
    size: [0.028, 0.028, 0.114]
    position: [0.3365, 0.033, 0.157]
    yaw: 2.334
    on: table
    mass: 0.185
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj04
    shape: cylinder
    radius: 0.014
    height: 0.106
    position: [0.313, -0.0235, 0.153]
    yaw: -3.051185307
    on: table
    mass: 0.12
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj05
    shape: box
    size: [0.028, 0.028, 0.103]
    position: [0.3435, -0.0785, 0.1515]
    yaw: -2.154185307
    on: table
    mass: 0.09
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj06
    shape: cylinder
    radius: 0.013
    height: 0.096
    position: [0.4065, -0.0855, 0.148]
    yaw: -1.256185307
    on: table
    mass: 0.125
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj07
    shape: cylinder
    radius: 0.015
    height: 0.087
    position: [0.4495, -0.0415, 0.1435]
    yaw: -0.3591853072
    on: table
    mass: 0.195
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj08
    shape: box
    size: [0.032, 0.039, 0.076]
    position: [0.5045, 0.4255, 0.138]
    yaw: 1.276
    on: table
    mass: 0.165
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj09
    shape: box
    size: [0.033, 0.028, 0.065]
    position: [0.427, -0.443, 0.1325]
    yaw: 1.116
    on: table
    mass: 0.18
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.0135
    height: 0.071
    position: [0.4565, 0.444, 0.1355]
    yaw: -0.113
    on: table
    mass: 0.175
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj11
    shape: cylinder
    radius: 0.0195
    height: 0.064
    position: [0.479, -0.437, 0.132]
    yaw: -0.713
    on: table
    mass: 0.17
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj12
    shape: box
    size: [0.026, 0.027, 0.068]
    position: [0.421, 0.415, 0.134]
    yaw: 0.799
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj13
    shape: box
    size: [0.026, 0.026, 0.061]
    position: [0.5245, -0.419, 0.1305]
    yaw: -1.691
    on: table
    mass: 0.105
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj14
    shape: cylinder
    radius: 0.0165
    height: 0.08
    position: [0.449, -0.1415, 0.14]
    yaw: -1.662
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
  - name: obj15
    shape: box
    size: [0.037, 0.039, 0.108]
    position: [0.478, 0.1495, 0.154]
    yaw: 2.443
    on: table
    mass: 0.175
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj16
    shape: box
    size: [0.035, 0.028, 0.062]
    position: [0.3865, -0.323, 0.131]
    yaw: 0.077
    on: table
    mass: 0.085
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj17
    shape: cylinder
    radius: 0.0185
    height: 0.115
    position: [0.378, 0.3295, 0.1575]
    yaw: -2.403
    on: table
    mass: 0.055
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj18
    shape: cylinder
    radius: 0.015
    height: 0.077
    position: [0.336, -0.2855, 0.1385]
    yaw: 1.489
    on: table
    mass: 0.065
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj19
    shape: box
    size: [0.03, 0.04, 0.068]
    position: [0.3335, 0.161, 0.134]
    yaw: 2.753
    on: table
    mass: 0.115
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj20
    shape: cylinder
    radius: 0.018
    height: 0.116
    position: [0.497, -0.3255, 0.158]
    yaw: -0.783
    on: table
    mass: 0.08
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj21
    shape: cylinder
    radius: 0.0135
    height: 0.114
    position: [0.2815, 0.2025, 0.157]
    yaw: -1.539
    on: table
    mass: 0.18
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj22
    shape: cylinder
    radius: 0.015
    height: 0.09
    position: [0.2995, 0.3225, 0.145]
    yaw: 2.074
    on: table
    mass: 0.15
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj23
    shape: box
    size: [0.035, 0.03, 0.093]
    position: [0.3935, -0.2165, 0.1465]
    yaw: 1.69
    on: table
    mass: 0.065
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj24
    shape: cylinder
    radius: 0.0195
    height: 0.109
    position: [0.471, -0.088, 0.1545]
    yaw: -2.613
    on: table
    mass: 0.12
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj25
    shape: box
    size: [0.028, 0.04, 0.111]
    position: [0.265, -0.321, 0.1555]
    yaw: -2.619
    on: table
    mass: 0.115
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj26
    shape: box
    size: [0.029, 0.032, 0.079]
    position: [0.345, -0.242, 0.1395]
    yaw: -1.961
    on: table
    mass: 0.075
    color: [0.6, 0.6, 0.6, 1]
    features: [light]
  - name: obj27
    shape: cylinder
    radius: 0.0135
    height: 0.103
    position: [0.344, -0.343, 0.1515]
    yaw: 1.976
    on: table
    mass: 0.085
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj28
    shape: cylinder
    radius: 0.018
    height: 0.102
    position: [0.43, 0.3215, 0.151]
    yaw: -2.279
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
  - name: obj29
    shape: cylinder
    radius: 0.0165
    height: 0.105
    position: [0.339, 0.2535, 0.1525]
    yaw: 0.187
    on: table
    mass: 0.195
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj30
    shape: cylinder
    radius: 0.018
    height: 0.104
    position: [0.5005, -0.2425, 0.152]
    yaw: -1.619
    on: table
    mass: 0.11
    color: [0.55, 0.35, 0.75, 1]
  - name: obj31
    shape: box
    size: [0.026, 0.028, 0.086]
    position: [0.425, -0.29, 0.143]
    yaw: -2.574
    on: table
    mass: 0.185
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj32
    shape: box
    size: [0.034, 0.033, 0.094]
    position: [0.399, 0.269, 0.147]
    yaw: 1.267
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj33
    shape: cylinder
    radius: 0.0135
    height: 0.069
    position: [0.4945, 0.213, 0.1345]
    yaw: 1.452
    on: table
    mass: 0.135
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj34
    shape: cylinder
    radius: 0.02
    height: 0.079
    position: [0.4315, 0.2175, 0.1395]
    yaw: -3.018
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj35
    shape: cylinder
    radius: 0.017
    height: 0.078
    position: [0.455, 0.108, 0.139]
    yaw: -1.917
    on: table
    mass: 0.105
    color: [0.95, 0.8, 0.15, 1]
  - name: obj36
    shape: cylinder
    radius: 0.0205
    height: 0.086
    position: [0.4995, -0.003, 0.143]
    yaw: 0.951
    on: table
    mass: 0.08
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj37
    shape: cylinder
    radius: 0.0205
    height: 0.07
    position: [0.4585, -0.215, 0.135]
    yaw: 0.264
    on: table
    mass: 0.14
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj38
    shape: cylinder
    radius: 0.021
    height: 0.108
    position: [0.2515, 0.3215, 0.154]
    yaw: -1.649
    on: table
    mass: 0.1
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj39
    shape: box
    size: [0.037, 0.036, 0.093]
    position: [0.4045, 0.1175, 0.1465]
    yaw: 3.104
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj40
    shape: box
    size: [0.033, 0.03, 0.105]
    position: [0.3925, -0.1465, 0.1525]
    yaw: 1.143
    on: table
    mass: 0.165
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
goal:
  - (holding ?arm red)
