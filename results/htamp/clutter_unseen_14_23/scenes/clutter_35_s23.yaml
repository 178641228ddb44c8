name: clutter_35_s23_v2
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 23, variant 2."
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
    height: 0.101
    position: [0.415, 0.024, 0.1505]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.015
    height: 0.106
    position: [0.4875, 0.053, 0.153]
    yaw: 0.378
    on: table
    mass: 0.05
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj02
    shape: box
    size: [0.031, 0.034, 0.088]
    position: [0.4365, 0.0945, 0.144]
    yaw: 1.276
    on: table
    mass: 0.14
    color: [0.2, 0.7, 0.75, 1]
  - name: obj03
    shape: box
    size: [0.036, 0.036, 0.097]
    position: [0.3705, 0.089, 0.1485]
    yaw: 2.174
    on: table
    mass: 0.055
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj04
    shape: cylinder
    radius: 0.013
    height: 0.097
    position: [0.342, 0.029, 0.1485]
    yaw: 3.071
    on: table
    mass: 0.125
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj05
    shape: cylinder
    radius: 0.017
    height: 0.119
    position: [0.361, -0.035, 0.1595]
    yaw: -2.314185307
    on: table
    mass: 0.08
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj06
    shape: cylinder
    radius: 0.0165
    height: 0.094
    position: [0.427, -0.0545, 0.147]
    yaw: -1.417185307
    on: table
    mass: 0.065
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj07
    shape: box
    size: [0.026, 0.028, 0.107]
    position: [0.478, -0.012, 0.1535]
    yaw: -0.5191853072
    on: table
    mass: 0.125
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj08
    shape: box
    size: [0.029, 0.041, 0.063]
    position: [0.5135, 0.421, 0.1315]
    yaw: 1.926
    on: table
    mass: 0.05
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj09
    shape: box
    size: [0.033, 0.041, 0.066]
    position: [0.473, -0.4385, 0.133]
    yaw: -2.379
    on: table
    mass: 0.155
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj10
    shape: box
    size: [0.036, 0.031, 0.063]
    position: [0.437, 0.4445, 0.1315]
    yaw: -1.507
    on: table
    mass: 0.06
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj11
    shape: box
    size: [0.033, 0.027, 0.065]
    position: [0.4225, -0.414, 0.1325]
    yaw: 1.672
    on: table
    mass: 0.135
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj12
    shape: cylinder
    radius: 0.0135
    height: 0.065
    position: [0.4765, 0.4565, 0.1325]
    yaw: 2.974
    on: table
    mass: 0.085
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj13
    shape: cylinder
    radius: 0.0135
    height: 0.073
    position: [0.5205, -0.4295, 0.1365]
    yaw: 0.817
    on: table
    mass: 0.08
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj14
    shape: cylinder
    radius: 0.013
    height: 0.077
    position: [0.502, 0.2995, 0.1385]
    yaw: 2.875
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj15
    shape: cylinder
    radius: 0.0135
    height: 0.077
    position: [0.264, 0.123, 0.1385]
    yaw: 2.158
    on: table
    mass: 0.05
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj16
    shape: box
    size: [0.037, 0.026, 0.115]
    position: [0.319, -0.326, 0.1575]
    yaw: -2.852
    on: table
    mass: 0.145
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj17
    shape: cylinder
    radius: 0.0195
    height: 0.086
    position: [0.3065, -0.257, 0.143]
    yaw: 1.795
    on: table
    mass: 0.075
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj18
    shape: box
    size: [0.026, 0.032, 0.093]
    position: [0.443, 0.16, 0.1465]
    yaw: -2.75
    on: table
    mass: 0.185
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj19
    shape: box
    size: [0.036, 0.032, 0.086]
    position: [0.3955, 0.245, 0.143]
    yaw: -1.171
    on: table
    mass: 0.175
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj20
    shape: box
    size: [0.036, 0.039, 0.085]
    position: [0.4875, -0.253, 0.1425]
    yaw: 2.537
    on: table
    mass: 0.105
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj21
    shape: box
    size: [0.028, 0.035, 0.099]
    position: [0.368, -0.309, 0.1495]
    yaw: -0.327
    on: table
    mass: 0.105
    color: [0.6, 0.6, 0.6, 1]
  - name: obj22
    shape: cylinder
    radius: 0.013
    height: 0.104
    position: [0.3815, -0.1335, 0.152]
    yaw: 2.995
    on: table
    mass: 0.195
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj23
    shape: box
    size: [0.025, 0.041, 0.092]
    position: [0.4555, -0.1585, 0.146]
    yaw: 0.472
    on: table
    mass: 0.095
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj24
    shape: box
    size: [0.028, 0.031, 0.079]
    position: [0.3555, 0.2995, 0.1395]
    yaw: -2.774
    on: table
    mass: 0.11
    color: [0.2, 0.7, 0.75, 1]
  - name: obj25
    shape: box
    size: [0.03, 0.028, 0.089]
    position: [0.262, -0.3165, 0.1445]
    yaw: -2.391
    on: table
    mass: 0.16
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj26
    shape: box
    size: [0.038, 0.034, 0.066]
    position: [0.357, -0.2565, 0.133]
    yaw: -1.46
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj27
    shape: cylinder
    radius: 0.013
    height: 0.117
    position: [0.455, 0.229, 0.1585]
    yaw: 1.6
    on: table
    mass: 0.15
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj28
    shape: cylinder
    radius: 0.018
    height: 0.078
    position: [0.4335, 0.327, 0.139]
    yaw: -2.232
    on: table
    mass: 0.15
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj29
    shape: cylinder
    radius: 0.018
    height: 0.108
    position: [0.3225, -0.1875, 0.154]
    yaw: 2.103
    on: table
    mass: 0.18
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj30
    shape: box
    size: [0.038, 0.038, 0.065]
    position: [0.4925, 0.2095, 0.1325]
    yaw: -0.383
    on: table
    mass: 0.085
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj31
    shape: box
    size: [0.037, 0.029, 0.119]
    position: [0.4175, -0.334, 0.1595]
    yaw: 1.333
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj32
    shape: box
    size: [0.03, 0.039, 0.092]
    position: [0.449, -0.1035, 0.146]
    yaw: -2.982
    on: table
    mass: 0.16
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj33
    shape: cylinder
    radius: 0.018
    height: 0.074
    position: [0.442, -0.212, 0.137]
    yaw: -0.3
    on: table
    mass: 0.145
    color: [0.9, 0.55, 0.2, 1]
  - name: obj34
    shape: cylinder
    radius: 0.0175
    height: 0.069
    position: [0.3775, -0.179, 0.1345]
    yaw: 3.073
    on: table
    mass: 0.165
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj35
    shape: box
    size: [0.034, 0.025, 0.071]
    position: [0.435, -0.2805, 0.1355]
    yaw: 3.119
    on: table
    mass: 0.085
    color: [0.95, 0.8, 0.15, 1]
goal:
  - (holding ?arm red)
