name: clutter_40_s8_v2
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 40 objects, side grasps only; seed 8, variant 2."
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
    height: 0.098
    position: [0.398, -0.022, 0.149]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0175
    height: 0.087
    position: [0.471, 0.013, 0.1435]
    yaw: 0.445
    on: table
    mass: 0.14
    color: [0.6, 0.6, 0.6, 1]
  - name: obj02
    shape: box
    size: [0.028, 0.035, 0.113]
    position: [0.4155, 0.053, 0.1565]
    yaw: 1.343
    on: table
    mass: 0.135
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj03
    shape: cylinder
    radius: 0.0145
    height: 0.094
    position: [0.351, 0.037, 0.147]
    yaw: 2.241
    on: table
    mass: 0.125
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj04
    shape: box
    size: [0.026, 0.035, 0.116]
    position: [0.321, -0.0215, 0.158]
    yaw: 3.138
    on: table
    mass: 0.145
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj05
    shape: box
    size: [0.035, 0.035, 0.093]
    position: [0.3505, -0.081, 0.1465]
    yaw: -2.247185307
    on: table
    mass: 0.09
    color: [0.95, 0.8, 0.15, 1]
  - name: obj06
    shape: box
    size: [0.031, 0.032, 0.117]
    position: [0.4145, -0.095, 0.1585]
    yaw: -1.350185307
    on: table
    mass: 0.195
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj07
    shape: box
    size: [0.034, 0.03, 0.112]
    position: [0.4675, -0.0555, 0.156]
    yaw: -0.4521853072
    on: table
    mass: 0.055
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj08
    shape: box
    size: [0.034, 0.036, 0.065]
    position: [0.4715, 0.4485, 0.1325]
    yaw: 1.417
    on: table
    mass: 0.15
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj09
    shape: box
    size: [0.035, 0.035, 0.068]
    position: [0.465, -0.4405, 0.134]
    yaw: 2.31
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj10
    shape: cylinder
    radius: 0.019
    height: 0.067
    position: [0.5205, 0.4455, 0.1335]
    yaw: -2.836
    on: table
    mass: 0.135
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj11
    shape: box
    size: [0.025, 0.025, 0.065]
    position: [0.5175, -0.446, 0.1325]
    yaw: 1.246
    on: table
    mass: 0.08
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj12
    shape: cylinder
    radius: 0.0125
    height: 0.071
    position: [0.4285, 0.432, 0.1355]
    yaw: -1.675
    on: table
    mass: 0.075
    color: [0.9, 0.55, 0.2, 1]
    features: [small, light]
  - name: obj13
    shape: box
    size: [0.04, 0.026, 0.079]
    position: [0.417, -0.4265, 0.1395]
    yaw: 1.441
    on: table
    mass: 0.18
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj14
    shape: cylinder
    radius: 0.0145
    height: 0.1
    position: [0.4615, 0.1715, 0.15]
    yaw: 2.947
    on: table
    mass: 0.135
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj15
    shape: box
    size: [0.04, 0.039, 0.111]
    position: [0.3115, -0.3205, 0.1555]
    yaw: -0.753
    on: table
    mass: 0.105
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj16
    shape: cylinder
    radius: 0.0165
    height: 0.095
    position: [0.4605, -0.2345, 0.1475]
    yaw: -0.875
    on: table
    mass: 0.105
    color: [0.9, 0.55, 0.2, 1]
  - name: obj17
    shape: box
    size: [0.031, 0.03, 0.092]
    position: [0.413, 0.2305, 0.146]
    yaw: 0.509
    on: table
    mass: 0.055
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj18
    shape: cylinder
    radius: 0.0165
    height: 0.067
    position: [0.493, -0.3155, 0.1335]
    yaw: 1.654
    on: table
    mass: 0.115
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj19
    shape: cylinder
    radius: 0.0195
    height: 0.078
    position: [0.483, -0.1785, 0.139]
    yaw: -3.018
    on: table
    mass: 0.09
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj20
    shape: cylinder
    radius: 0.015
    height: 0.097
    position: [0.4975, -0.2635, 0.1485]
    yaw: 0.33
    on: table
    mass: 0.16
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj21
    shape: cylinder
    radius: 0.0205
    height: 0.109
    position: [0.4205, -0.3165, 0.1545]
    yaw: 0.407
    on: table
    mass: 0.105
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj22
    shape: box
    size: [0.036, 0.039, 0.069]
    position: [0.4835, 0.249, 0.1345]
    yaw: 0.514
    on: table
    mass: 0.115
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj23
    shape: box
    size: [0.028, 0.027, 0.091]
    position: [0.252, 0.282, 0.1455]
    yaw: 2.599
    on: table
    mass: 0.13
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj24
    shape: box
    size: [0.028, 0.029, 0.085]
    position: [0.4205, -0.207, 0.1425]
    yaw: 1.132
    on: table
    mass: 0.195
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj25
    shape: cylinder
    radius: 0.0145
    height: 0.093
    position: [0.4945, 0.1475, 0.1465]
    yaw: 0.702
    on: table
    mass: 0.145
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj26
    shape: box
    size: [0.035, 0.027, 0.106]
    position: [0.322, 0.302, 0.153]
    yaw: 2.843
    on: table
    mass: 0.13
    color: [0.95, 0.8, 0.15, 1]
  - name: obj27
    shape: box
    size: [0.035, 0.029, 0.115]
    position: [0.359, -0.223, 0.1575]
    yaw: -1.063
    on: table
    mass: 0.11
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj28
    shape: box
    size: [0.037, 0.029, 0.117]
    position: [0.311, 0.2105, 0.1585]
    yaw: 0.878
    on: table
    mass: 0.06
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj29
    shape: cylinder
    radius: 0.0155
    height: 0.08
    position: [0.372, 0.283, 0.14]
    yaw: -1.179
    on: table
    mass: 0.185
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj30
    shape: box
    size: [0.042, 0.042, 0.099]
    position: [0.408, 0.1745, 0.1495]
    yaw: -2.72
    on: table
    mass: 0.2
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj31
    shape: box
    size: [0.042, 0.026, 0.109]
    position: [0.382, -0.263, 0.1545]
    yaw: 0.81
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj32
    shape: box
    size: [0.029, 0.03, 0.105]
    position: [0.371, 0.337, 0.1525]
    yaw: 0.484
    on: table
    mass: 0.095
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj33
    shape: box
    size: [0.039, 0.037, 0.076]
    position: [0.455, 0.0945, 0.138]
    yaw: 1.995
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj34
    shape: cylinder
    radius: 0.018
    height: 0.12
    position: [0.431, 0.3275, 0.16]
    yaw: 2.504
    on: table
    mass: 0.115
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj35
    shape: cylinder
    radius: 0.014
    height: 0.107
    position: [0.3835, 0.126, 0.1535]
    yaw: 2.633
    on: table
    mass: 0.18
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj36
    shape: box
    size: [0.042, 0.037, 0.107]
    position: [0.263, 0.332, 0.1535]
    yaw: 0.839
    on: table
    mass: 0.19
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj37
    shape: cylinder
    radius: 0.017
    height: 0.083
    position: [0.329, -0.2665, 0.1415]
    yaw: -1.718
    on: table
    mass: 0.105
    color: [0.55, 0.35, 0.75, 1]
  - name: obj38
    shape: box
    size: [0.03, 0.035, 0.087]
    position: [0.409, -0.153, 0.1435]
    yaw: 0.348
    on: table
    mass: 0.14
    color: [0.55, 0.35, 0.75, 1]
  - name: obj39
    shape: box
    size: [0.029, 0.04, 0.089]
    position: [0.4525, -0.126, 0.1445]
    yaw: -0.61
    on: table
    mass: 0.085
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj40
    shape: box
    size: [0.038, 0.041, 0.117]
    position: [0.349, 0.1715, 0.1585]
    yaw: 3.069
    on: table
    mass: 0.12
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
goal:
  - (holding ?arm red)
