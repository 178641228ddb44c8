name: clutter_40_s9_v18
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 40 objects, side grasps only; seed 9, variant 18."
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
    position: [0.41, 0.012, 0.15]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.032, 0.036, 0.088]
    position: [0.4775, 0.045, 0.144]
    yaw: 0.455
    on: table
    mass: 0.19
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj02
    shape: cylinder
    radius: 0.0155
    height: 0.116
    position: [0.427, 0.0895, 0.158]
    yaw: 1.352
    on: table
    mass: 0.165
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj03
    shape: cylinder
    radius: 0.015
    height: 0.114
    position: [0.362, 0.0715, 0.157]
    yaw: 2.25
    on: table
    mass: 0.08
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj04
    shape: box
    size: [0.034, 0.027, 0.114]
    position: [0.327, 0.0115, 0.157]
    yaw: -3.135185307
    on: table
    mass: 0.165
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj05
    shape: box
    size: [0.03, 0.025, 0.116]
    position: [0.363, -0.0475, 0.158]
    yaw: -2.238185307
    on: table
    mass: 0.195
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj06
    shape: cylinder
    radius: 0.0125
    height: 0.11
    position: [0.427, -0.06, 0.155]
    yaw: -1.340185307
    on: table
    mass: 0.05
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj07
    shape: box
    size: [0.033, 0.034, 0.12]
    position: [0.478, -0.0205, 0.16]
    yaw: -0.4431853072
    on: table
    mass: 0.055
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj08
    shape: cylinder
    radius: 0.02
    height: 0.076
    position: [0.4245, 0.4225, 0.138]
    yaw: -0.978
    on: table
    mass: 0.075
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj09
    shape: box
    size: [0.028, 0.036, 0.074]
    position: [0.4255, -0.4395, 0.137]
    yaw: 0.395
    on: table
    mass: 0.185
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj10
    shape: box
    size: [0.03, 0.029, 0.068]
    position: [0.4655, 0.4545, 0.134]
    yaw: 2.841
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj11
    shape: box
    size: [0.036, 0.036, 0.078]
    position: [0.474, -0.4255, 0.139]
    yaw: 1.261
    on: table
    mass: 0.06
    color: [0.2, 0.45, 0.85, 1]
    features: [light]
  - name: obj12
    shape: cylinder
    radius: 0.013
    height: 0.067
    position: [0.5105, 0.426, 0.1335]
    yaw: 0.532
    on: table
    mass: 0.155
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj13
    shape: cylinder
    radius: 0.016
    height: 0.071
    position: [0.5205, -0.4555, 0.1355]
    yaw: -2.396
    on: table
    mass: 0.165
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj14
    shape: cylinder
    radius: 0.015
    height: 0.098
    position: [0.4455, 0.309, 0.149]
    yaw: -2.893
    on: table
    mass: 0.095
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj15
    shape: cylinder
    radius: 0.013
    height: 0.089
    position: [0.3535, 0.2685, 0.1445]
    yaw: 1.543
    on: table
    mass: 0.16
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj16
    shape: cylinder
    radius: 0.0175
    height: 0.114
    position: [0.2805, -0.307, 0.157]
    yaw: -1.706
    on: table
    mass: 0.14
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj17
    shape: cylinder
    radius: 0.0195
    height: 0.117
    position: [0.426, -0.2765, 0.1585]
    yaw: -2.559
    on: table
    mass: 0.105
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj18
    shape: cylinder
    radius: 0.0185
    height: 0.115
    position: [0.381, -0.156, 0.1575]
    yaw: -0.184
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj19
    shape: cylinder
    radius: 0.017
    height: 0.075
    position: [0.403, -0.324, 0.1375]
    yaw: 2.308
    on: table
    mass: 0.105
    color: [0.95, 0.8, 0.15, 1]
  - name: obj20
    shape: box
    size: [0.028, 0.031, 0.093]
    position: [0.388, -0.21, 0.1465]
    yaw: 1.587
    on: table
    mass: 0.165
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj21
    shape: cylinder
    radius: 0.0185
    height: 0.098
    position: [0.467, 0.148, 0.149]
    yaw: -1.199
    on: table
    mass: 0.125
    color: [0.55, 0.35, 0.75, 1]
  - name: obj22
    shape: cylinder
    radius: 0.019
    height: 0.094
    position: [0.3425, -0.206, 0.147]
    yaw: -3.055
    on: table
    mass: 0.055
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj23
    shape: cylinder
    radius: 0.013
    height: 0.065
    position: [0.504, -0.208, 0.1325]
    yaw: -2.49
    on: table
    mass: 0.1
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj24
    shape: box
    size: [0.033, 0.027, 0.09]
    position: [0.286, 0.3095, 0.145]
    yaw: 1.798
    on: table
    mass: 0.14
    color: [0.2, 0.7, 0.75, 1]
  - name: obj25
    shape: cylinder
    radius: 0.02
    height: 0.063
    position: [0.452, 0.219, 0.1315]
    yaw: 1.437
    on: table
    mass: 0.19
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj26
    shape: box
    size: [0.04, 0.032, 0.105]
    position: [0.435, -0.2155, 0.1525]
    yaw: 1.64
    on: table
    mass: 0.165
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj27
    shape: cylinder
    radius: 0.02
    height: 0.105
    position: [0.476, -0.109, 0.1525]
    yaw: 2.977
    on: table
    mass: 0.115
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj28
    shape: cylinder
    radius: 0.016
    height: 0.099
    position: [0.4395, 0.2635, 0.1495]
    yaw: -2.251
    on: table
    mass: 0.165
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj29
    shape: box
    size: [0.033, 0.028, 0.08]
    position: [0.4895, 0.3065, 0.14]
    yaw: 1.451
    on: table
    mass: 0.145
    color: [0.9, 0.55, 0.2, 1]
  - name: obj30
    shape: box
    size: [0.031, 0.041, 0.061]
    position: [0.479, -0.28, 0.1305]
    yaw: 2.488
    on: table
    mass: 0.06
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj31
    shape: cylinder
    radius: 0.021
    height: 0.108
    position: [0.392, 0.2295, 0.154]
    yaw: 2.538
    on: table
    mass: 0.13
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj32
    shape: cylinder
    radius: 0.0185
    height: 0.116
    position: [0.3115, -0.249, 0.158]
    yaw: 2.288
    on: table
    mass: 0.145
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj33
    shape: cylinder
    radius: 0.017
    height: 0.092
    position: [0.3985, 0.179, 0.146]
    yaw: 2.024
    on: table
    mass: 0.11
    color: [0.45, 0.3, 0.2, 1]
  - name: obj34
    shape: box
    size: [0.04, 0.027, 0.075]
    position: [0.494, -0.1535, 0.1375]
    yaw: 0.718
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj35
    shape: box
    size: [0.027, 0.04, 0.07]
    position: [0.3945, 0.338, 0.135]
    yaw: -1.769
    on: table
    mass: 0.055
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj36
    shape: cylinder
    radius: 0.0175
    height: 0.072
    position: [0.4995, 0.1895, 0.136]
    yaw: 1.333
    on: table
    mass: 0.1
    color: [0.9, 0.55, 0.2, 1]
  - name: obj37
    shape: cylinder
    radius: 0.015
    height: 0.072
    position: [0.4295, -0.1035, 0.136]
    yaw: -0.719
    on: table
    mass: 0.18
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj38
    shape: cylinder
    radius: 0.014
    height: 0.119
    position: [0.369, -0.2665, 0.1595]
    yaw: -1.059
    on: table
    mass: 0.1
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj39
    shape: box
    size: [0.026, 0.033, 0.119]
    position: [0.323, 0.249, 0.1595]
    yaw: -2.514
    on: table
    mass: 0.065
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj40
    shape: cylinder
    radius: 0.014
    height: 0.072
    position: [0.5055, 0.2495, 0.136]
    yaw: 1.536
    on: table
    mass: 0.09
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
goal:
  - (holding ?arm red)
