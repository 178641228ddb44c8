name: clutter_35_s19_v28
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 19, variant 28."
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
    height: 0.097
    position: [0.385, 0.019, 0.1485]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.03, 0.031, 0.103]
    position: [0.4375, 0.0715, 0.1515]
    yaw: 0.789
    on: table
    mass: 0.16
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj02
    shape: box
    size: [0.028, 0.032, 0.097]
    position: [0.377, 0.0895, 0.1485]
    yaw: 1.686
    on: table
    mass: 0.105
    color: [0.55, 0.35, 0.75, 1]
  - name: obj03
    shape: box
    size: [0.034, 0.025, 0.086]
    position: [0.3205, 0.059, 0.143]
    yaw: 2.584
    on: table
    mass: 0.1
    color: [0.9, 0.55, 0.2, 1]
  - name: obj04
    shape: cylinder
    radius: 0.015
    height: 0.118
    position: [0.315, -0.0055, 0.159]
    yaw: -2.801185307
    on: table
    mass: 0.13
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj05
    shape: box
    size: [0.03, 0.031, 0.117]
    position: [0.3625, -0.0465, 0.1585]
    yaw: -1.904185307
    on: table
    mass: 0.055
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj06
    shape: box
    size: [0.035, 0.032, 0.099]
    position: [0.4245, -0.043, 0.1495]
    yaw: -1.006185307
    on: table
    mass: 0.09
    color: [0.15, 0.65, 0.3, 1]
  - name: obj07
    shape: box
    size: [0.026, 0.033, 0.116]
    position: [0.455, 0.0115, 0.158]
    yaw: -0.1091853072
    on: table
    mass: 0.12
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj08
    shape: cylinder
    radius: 0.0165
    height: 0.07
    position: [0.431, 0.428, 0.135]
    yaw: 1.688
    on: table
    mass: 0.175
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj09
    shape: cylinder
    radius: 0.0185
    height: 0.074
    position: [0.422, -0.4375, 0.137]
    yaw: 1.396
    on: table
    mass: 0.13
    color: [0.95, 0.8, 0.15, 1]
  - name: obj10
    shape: box
    size: [0.028, 0.026, 0.071]
    position: [0.478, 0.4145, 0.1355]
    yaw: -0.13
    on: table
    mass: 0.175
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj11
    shape: box
    size: [0.033, 0.041, 0.06]
    position: [0.5085, -0.438, 0.13]
    yaw: -1.519
    on: table
    mass: 0.18
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj12
    shape: box
    size: [0.031, 0.035, 0.064]
    position: [0.514, 0.451, 0.132]
    yaw: 0.469
    on: table
    mass: 0.135
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj13
    shape: cylinder
    radius: 0.016
    height: 0.078
    position: [0.4615, -0.412, 0.139]
    yaw: 0.407
    on: table
    mass: 0.155
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj14
    shape: cylinder
    radius: 0.019
    height: 0.067
    position: [0.2475, 0.197, 0.1335]
    yaw: 0.189
    on: table
    mass: 0.2
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj15
    shape: box
    size: [0.037, 0.032, 0.107]
    position: [0.4495, -0.133, 0.1535]
    yaw: 0.797
    on: table
    mass: 0.195
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj16
    shape: cylinder
    radius: 0.0135
    height: 0.083
    position: [0.446, -0.277, 0.1415]
    yaw: 2.438
    on: table
    mass: 0.145
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj17
    shape: box
    size: [0.039, 0.034, 0.078]
    position: [0.377, 0.274, 0.139]
    yaw: -2.653
    on: table
    mass: 0.115
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj18
    shape: box
    size: [0.042, 0.039, 0.075]
    position: [0.37, 0.1665, 0.1375]
    yaw: 0.843
    on: table
    mass: 0.125
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj19
    shape: box
    size: [0.036, 0.033, 0.063]
    position: [0.2615, 0.26, 0.1315]
    yaw: 0.002
    on: table
    mass: 0.085
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj20
    shape: cylinder
    radius: 0.0125
    height: 0.099
    position: [0.2835, 0.1715, 0.1495]
    yaw: -2.81
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj21
    shape: box
    size: [0.04, 0.041, 0.114]
    position: [0.469, 0.3045, 0.157]
    yaw: -2.904
    on: table
    mass: 0.175
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj22
    shape: cylinder
    radius: 0.02
    height: 0.069
    position: [0.4675, 0.209, 0.1345]
    yaw: 2.168
    on: table
    mass: 0.055
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj23
    shape: box
    size: [0.039, 0.036, 0.067]
    position: [0.4005, -0.3285, 0.1335]
    yaw: 1.755
    on: table
    mass: 0.085
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj24
    shape: cylinder
    radius: 0.0205
    height: 0.097
    position: [0.4175, 0.1395, 0.1485]
    yaw: -2.413
    on: table
    mass: 0.165
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj25
    shape: cylinder
    radius: 0.013
    height: 0.069
    position: [0.3105, 0.2575, 0.1345]
    yaw: -0.053
    on: table
    mass: 0.055
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj26
    shape: cylinder
    radius: 0.017
    height: 0.068
    position: [0.4755, 0.1505, 0.134]
    yaw: -2.854
    on: table
    mass: 0.06
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj27
    shape: cylinder
    radius: 0.02
    height: 0.083
    position: [0.364, -0.2785, 0.1415]
    yaw: 2.533
    on: table
    mass: 0.18
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj28
    shape: box
    size: [0.033, 0.041, 0.102]
    position: [0.4195, -0.195, 0.151]
    yaw: -3.045
    on: table
    mass: 0.17
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj29
    shape: cylinder
    radius: 0.0205
    height: 0.072
    position: [0.4925, -0.307, 0.136]
    yaw: 1.497
    on: table
    mass: 0.175
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj30
    shape: cylinder
    radius: 0.019
    height: 0.104
    position: [0.48, -0.051, 0.152]
    yaw: -2.583
    on: table
    mass: 0.09
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj31
    shape: box
    size: [0.033, 0.035, 0.072]
    position: [0.4075, 0.228, 0.136]
    yaw: 0.423
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
  - name: obj32
    shape: box
    size: [0.033, 0.038, 0.098]
    position: [0.3085, -0.309, 0.149]
    yaw: 2.148
    on: table
    mass: 0.1
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj33
    shape: box
    size: [0.028, 0.037, 0.105]
    position: [0.3535, 0.226, 0.1525]
    yaw: -2.62
    on: table
    mass: 0.135
    color: [0.95, 0.8, 0.15, 1]
  - name: obj34
    shape: box
    size: [0.028, 0.031, 0.093]
    position: [0.336, 0.3265, 0.1465]
    yaw: -0.703
    on: table
    mass: 0.105
    color: [0.9, 0.55, 0.2, 1]
  - name: obj35
    shape: box
    size: [0.032, 0.031, 0.07]
    position: [0.495, 0.0655, 0.135]
    yaw: -0.425
    on: table
    mass: 0.185
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
goal:
  - (holding ?arm red)
