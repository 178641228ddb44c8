name: clutter_40_s11_v16
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 40 objects, side grasps only; seed 11, variant 16."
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
    height: 0.106
    position: [0.381, -0.026, 0.153]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.035, 0.031, 0.087]
    position: [0.448, 0.005, 0.1435]
    yaw: 0.436
    on: table
    mass: 0.14
    color: [0.2, 0.45, 0.85, 1]
  - name: obj02
    shape: box
    size: [0.035, 0.03, 0.105]
    position: [0.3985, 0.0465, 0.1525]
    yaw: 1.333
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
  - name: obj03
    shape: cylinder
    radius: 0.0165
    height: 0.115
    position: [0.3325, 0.0365, 0.1575]
    yaw: 2.231
    on: table
    mass: 0.175
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj04
    shape: cylinder
    radius: 0.016
    height: 0.115
    position: [0.3055, -0.025, 0.1575]
    yaw: 3.129
    on: table
    mass: 0.09
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj05
    shape: cylinder
    radius: 0.017
    height: 0.086
    position: [0.332, -0.086, 0.143]
    yaw: -2.257185307
    on: table
    mass: 0.14
    color: [0.45, 0.3, 0.2, 1]
  - name: obj06
    shape: cylinder
    radius: 0.017
    height: 0.108
    position: [0.3975, -0.1035, 0.154]
    yaw: -1.359185307
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
  - name: obj07
    shape: cylinder
    radius: 0.0125
    height: 0.115
    position: [0.443, -0.057, 0.1575]
    yaw: -0.4621853072
    on: table
    mass: 0.155
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj08
    shape: cylinder
    radius: 0.0175
    height: 0.066
    position: [0.488, 0.4565, 0.133]
    yaw: 0.157
    on: table
    mass: 0.13
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj09
    shape: cylinder
    radius: 0.0175
    height: 0.072
    position: [0.495, -0.4235, 0.136]
    yaw: 0.904
    on: table
    mass: 0.135
    color: [0.6, 0.6, 0.6, 1]
  - name: obj10
    shape: box
    size: [0.033, 0.033, 0.07]
    position: [0.438, 0.437, 0.135]
    yaw: -0.976
    on: table
    mass: 0.14
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj11
    shape: cylinder
    radius: 0.0155
    height: 0.072
    position: [0.4245, -0.4285, 0.136]
    yaw: 1.591
    on: table
    mass: 0.17
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj12
    shape: cylinder
    radius: 0.0135
    height: 0.076
    position: [0.515, 0.4225, 0.138]
    yaw: 2.525
    on: table
    mass: 0.115
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj13
    shape: cylinder
    radius: 0.0155
    height: 0.065
    position: [0.455, -0.459, 0.1325]
    yaw: 2.57
    on: table
    mass: 0.11
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj14
    shape: box
    size: [0.035, 0.039, 0.086]
    position: [0.336, -0.2865, 0.143]
    yaw: 2.544
    on: table
    mass: 0.105
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj15
    shape: box
    size: [0.037, 0.041, 0.092]
    position: [0.3075, 0.248, 0.146]
    yaw: -2.708
    on: table
    mass: 0.195
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj16
    shape: box
    size: [0.027, 0.033, 0.08]
    position: [0.481, 0.256, 0.14]
    yaw: 0.179
    on: table
    mass: 0.06
    color: [0.2, 0.45, 0.85, 1]
    features: [light]
  - name: obj17
    shape: box
    size: [0.029, 0.03, 0.066]
    position: [0.4255, 0.1365, 0.133]
    yaw: 1.542
    on: table
    mass: 0.095
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj18
    shape: cylinder
    radius: 0.0165
    height: 0.106
    position: [0.395, 0.2405, 0.153]
    yaw: -2.142
    on: table
    mass: 0.135
    color: [0.2, 0.45, 0.85, 1]
  - name: obj19
    shape: cylinder
    radius: 0.0165
    height: 0.095
    position: [0.4795, 0.3375, 0.1475]
    yaw: 2.524
    on: table
    mass: 0.145
    color: [0.2, 0.7, 0.75, 1]
  - name: obj20
    shape: cylinder
    radius: 0.019
    height: 0.117
    position: [0.408, 0.2995, 0.1585]
    yaw: -1.502
    on: table
    mass: 0.165
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj21
    shape: box
    size: [0.036, 0.026, 0.102]
    position: [0.3175, 0.3315, 0.151]
    yaw: 1.877
    on: table
    mass: 0.1
    color: [0.45, 0.3, 0.2, 1]
  - name: obj22
    shape: cylinder
    radius: 0.021
    height: 0.085
    position: [0.398, -0.2985, 0.1425]
    yaw: -1.087
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj23
    shape: cylinder
    radius: 0.0135
    height: 0.086
    position: [0.295, -0.3295, 0.143]
    yaw: -1.301
    on: table
    mass: 0.145
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj24
    shape: cylinder
    radius: 0.0135
    height: 0.064
    position: [0.365, 0.3305, 0.132]
    yaw: 0.982
    on: table
    mass: 0.065
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj25
    shape: box
    size: [0.037, 0.034, 0.062]
    position: [0.455, -0.271, 0.131]
    yaw: 0.514
    on: table
    mass: 0.18
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj26
    shape: cylinder
    radius: 0.019
    height: 0.061
    position: [0.3735, -0.1975, 0.1305]
    yaw: -1.938
    on: table
    mass: 0.055
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj27
    shape: box
    size: [0.041, 0.029, 0.099]
    position: [0.485, -0.3155, 0.1495]
    yaw: 1.1
    on: table
    mass: 0.075
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj28
    shape: cylinder
    radius: 0.014
    height: 0.116
    position: [0.3155, -0.21, 0.158]
    yaw: -1.075
    on: table
    mass: 0.17
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj29
    shape: box
    size: [0.034, 0.033, 0.061]
    position: [0.41, 0.186, 0.1305]
    yaw: 1.096
    on: table
    mass: 0.09
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj30
    shape: cylinder
    radius: 0.0175
    height: 0.077
    position: [0.487, 0.127, 0.1385]
    yaw: 1.981
    on: table
    mass: 0.19
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj31
    shape: cylinder
    radius: 0.0175
    height: 0.076
    position: [0.45, -0.154, 0.138]
    yaw: -2.939
    on: table
    mass: 0.17
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj32
    shape: cylinder
    radius: 0.0135
    height: 0.068
    position: [0.4465, -0.195, 0.134]
    yaw: 0.757
    on: table
    mass: 0.08
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj33
    shape: cylinder
    radius: 0.0135
    height: 0.109
    position: [0.2635, -0.2845, 0.1545]
    yaw: 1.211
    on: table
    mass: 0.115
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj34
    shape: cylinder
    radius: 0.02
    height: 0.088
    position: [0.4675, 0.06, 0.144]
    yaw: 0.092
    on: table
    mass: 0.115
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj35
    shape: cylinder
    radius: 0.0145
    height: 0.068
    position: [0.3625, 0.177, 0.134]
    yaw: -0.02
    on: table
    mass: 0.13
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj36
    shape: box
    size: [0.04, 0.042, 0.088]
    position: [0.475, 0.1845, 0.144]
    yaw: -0.84
    on: table
    mass: 0.2
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj37
    shape: box
    size: [0.029, 0.027, 0.063]
    position: [0.275, 0.2985, 0.1315]
    yaw: -1.877
    on: table
    mass: 0.115
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj38
    shape: box
    size: [0.03, 0.026, 0.075]
    position: [0.48, -0.217, 0.1375]
    yaw: -0.857
    on: table
    mass: 0.175
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj39
    shape: box
    size: [0.03, 0.03, 0.077]
    position: [0.386, 0.101, 0.1385]
    yaw: -0.895
    on: table
    mass: 0.05
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj40
    shape: cylinder
    radius: 0.018
    height: 0.078
    position: [0.481, -0.114, 0.139]
    yaw: 1.681
    on: table
    mass: 0.08
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
goal:
  - (holding ?arm red)
