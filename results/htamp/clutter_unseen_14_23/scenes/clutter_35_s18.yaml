name: clutter_35_s18_v13
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 18, variant 13."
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
    height: 0.105
    position: [0.381, -0.028, 0.1525]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0175
    height: 0.119
    position: [0.4425, 0.024, 0.1595]
    yaw: 0.702
    on: table
    mass: 0.11
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj02
    shape: box
    size: [0.028, 0.034, 0.093]
    position: [0.379, 0.0435, 0.1465]
    yaw: 1.599
    on: table
    mass: 0.155
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj03
    shape: box
    size: [0.028, 0.03, 0.096]
    position: [0.325, 0.014, 0.148]
    yaw: 2.497
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj04
    shape: box
    size: [0.032, 0.025, 0.091]
    position: [0.309, -0.0465, 0.1455]
    yaw: -2.888185307
    on: table
    mass: 0.15
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj05
    shape: box
    size: [0.026, 0.032, 0.117]
    position: [0.3515, -0.0945, 0.1585]
    yaw: -1.991185307
    on: table
    mass: 0.135
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj06
    shape: cylinder
    radius: 0.014
    height: 0.096
    position: [0.4145, -0.093, 0.148]
    yaw: -1.093185307
    on: table
    mass: 0.115
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj07
    shape: cylinder
    radius: 0.014
    height: 0.099
    position: [0.457, -0.043, 0.1495]
    yaw: -0.1961853072
    on: table
    mass: 0.12
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj08
    shape: box
    size: [0.038, 0.031, 0.077]
    position: [0.4665, 0.442, 0.1385]
    yaw: 0.561
    on: table
    mass: 0.065
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj09
    shape: cylinder
    radius: 0.0175
    height: 0.063
    position: [0.432, -0.45, 0.1315]
    yaw: -0.45
    on: table
    mass: 0.195
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.0205
    height: 0.07
    position: [0.519, 0.423, 0.135]
    yaw: -0.662
    on: table
    mass: 0.095
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj11
    shape: box
    size: [0.028, 0.027, 0.066]
    position: [0.4995, -0.4245, 0.133]
    yaw: -0.904
    on: table
    mass: 0.195
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj12
    shape: box
    size: [0.038, 0.028, 0.067]
    position: [0.417, 0.4195, 0.1335]
    yaw: -1.505
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj13
    shape: cylinder
    radius: 0.013
    height: 0.073
    position: [0.5205, -0.4575, 0.1365]
    yaw: -2.301
    on: table
    mass: 0.105
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj14
    shape: cylinder
    radius: 0.015
    height: 0.07
    position: [0.3475, 0.259, 0.135]
    yaw: 2.268
    on: table
    mass: 0.155
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj15
    shape: box
    size: [0.029, 0.041, 0.065]
    position: [0.463, 0.232, 0.1325]
    yaw: 0.8
    on: table
    mass: 0.135
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj16
    shape: cylinder
    radius: 0.0135
    height: 0.097
    position: [0.411, 0.0915, 0.1485]
    yaw: 0.191
    on: table
    mass: 0.06
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj17
    shape: cylinder
    radius: 0.013
    height: 0.11
    position: [0.398, 0.312, 0.155]
    yaw: -0.129
    on: table
    mass: 0.115
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj18
    shape: box
    size: [0.03, 0.03, 0.078]
    position: [0.3025, 0.119, 0.139]
    yaw: 2.765
    on: table
    mass: 0.155
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj19
    shape: box
    size: [0.028, 0.029, 0.093]
    position: [0.3835, 0.186, 0.1465]
    yaw: 2.718
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj20
    shape: cylinder
    radius: 0.0205
    height: 0.102
    position: [0.333, 0.1665, 0.151]
    yaw: -0.675
    on: table
    mass: 0.075
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj21
    shape: cylinder
    radius: 0.0155
    height: 0.073
    position: [0.3885, -0.295, 0.1365]
    yaw: 1.211
    on: table
    mass: 0.08
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj22
    shape: cylinder
    radius: 0.018
    height: 0.12
    position: [0.461, -0.235, 0.16]
    yaw: 0.74
    on: table
    mass: 0.175
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj23
    shape: cylinder
    radius: 0.014
    height: 0.077
    position: [0.3955, 0.257, 0.1385]
    yaw: -2.623
    on: table
    mass: 0.18
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj24
    shape: cylinder
    radius: 0.0205
    height: 0.092
    position: [0.466, 0.13, 0.146]
    yaw: 1.789
    on: table
    mass: 0.115
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj25
    shape: cylinder
    radius: 0.02
    height: 0.099
    position: [0.4535, 0.3085, 0.1495]
    yaw: -2.987
    on: table
    mass: 0.105
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj26
    shape: cylinder
    radius: 0.0135
    height: 0.107
    position: [0.358, 0.3065, 0.1535]
    yaw: 0.253
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj27
    shape: cylinder
    radius: 0.0165
    height: 0.087
    position: [0.47, -0.3075, 0.1435]
    yaw: 0.813
    on: table
    mass: 0.105
    color: [0.95, 0.8, 0.15, 1]
  - name: obj28
    shape: box
    size: [0.042, 0.036, 0.11]
    position: [0.4845, -0.081, 0.155]
    yaw: -2.569
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj29
    shape: box
    size: [0.027, 0.026, 0.064]
    position: [0.2655, 0.3345, 0.132]
    yaw: -0.111
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj30
    shape: cylinder
    radius: 0.014
    height: 0.068
    position: [0.4455, -0.1615, 0.134]
    yaw: 0.502
    on: table
    mass: 0.11
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj31
    shape: box
    size: [0.027, 0.029, 0.066]
    position: [0.4485, 0.1775, 0.133]
    yaw: 0.381
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj32
    shape: cylinder
    radius: 0.013
    height: 0.099
    position: [0.297, 0.261, 0.1495]
    yaw: -1.187
    on: table
    mass: 0.105
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj33
    shape: cylinder
    radius: 0.017
    height: 0.062
    position: [0.468, 0.082, 0.131]
    yaw: -1.43
    on: table
    mass: 0.06
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj34
    shape: box
    size: [0.03, 0.038, 0.084]
    position: [0.249, 0.269, 0.142]
    yaw: -2.324
    on: table
    mass: 0.135
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj35
    shape: box
    size: [0.04, 0.041, 0.091]
    position: [0.496, 0.016, 0.1455]
    yaw: -0.026
    on: table
    mass: 0.06
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
goal:
  - (holding ?arm red)
