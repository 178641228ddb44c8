name: clutter_35_s14
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 14."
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
    height: 0.103
    position: [0.404, 0.029, 0.1515]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.032, 0.025, 0.101]
    position: [0.4585, 0.0675, 0.1505]
    yaw: 0.617
    on: table
    mass: 0.08
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj02
    shape: box
    size: [0.028, 0.033, 0.112]
    position: [0.4075, 0.0955, 0.156]
    yaw: 1.515
    on: table
    mass: 0.195
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj03
    shape: cylinder
    radius: 0.0135
    height: 0.1
    position: [0.3545, 0.0735, 0.15]
    yaw: 2.413
    on: table
    mass: 0.165
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj04
    shape: cylinder
    radius: 0.0135
    height: 0.09
    position: [0.3425, 0.0185, 0.145]
    yaw: -2.973185307
    on: table
    mass: 0.185
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj05
    shape: box
    size: [0.034, 0.029, 0.109]
    position: [0.37, -0.0325, 0.1545]
    yaw: -2.075185307
    on: table
    mass: 0.12
    color: [0.15, 0.65, 0.3, 1]
  - name: obj06
    shape: cylinder
    radius: 0.016
    height: 0.108
    position: [0.428, -0.029, 0.154]
    yaw: -1.178185307
    on: table
    mass: 0.11
    color: [0.45, 0.3, 0.2, 1]
  - name: obj07
    shape: cylinder
    radius: 0.0165
    height: 0.096
    position: [0.4675, 0.0105, 0.148]
    yaw: -0.2801853072
    on: table
    mass: 0.105
    color: [0.55, 0.35, 0.75, 1]
  - name: obj08
    shape: box
    size: [0.033, 0.03, 0.068]
    position: [0.478, 0.4275, 0.134]
    yaw: 1.534
    on: table
    mass: 0.11
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj09
    shape: box
    size: [0.029, 0.027, 0.069]
    position: [0.4505, -0.424, 0.1345]
    yaw: -0.473
    on: table
    mass: 0.115
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj10
    shape: box
    size: [0.039, 0.034, 0.068]
    position: [0.426, 0.4335, 0.134]
    yaw: 1.919
    on: table
    mass: 0.105
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj11
    shape: box
    size: [0.033, 0.027, 0.061]
    position: [0.4915, -0.455, 0.1305]
    yaw: 2.772
    on: table
    mass: 0.18
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj12
    shape: box
    size: [0.028, 0.041, 0.072]
    position: [0.5235, 0.424, 0.136]
    yaw: 3.112
    on: table
    mass: 0.125
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj13
    shape: cylinder
    radius: 0.018
    height: 0.076
    position: [0.521, -0.4175, 0.138]
    yaw: -2.446
    on: table
    mass: 0.15
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj14
    shape: box
    size: [0.033, 0.026, 0.083]
    position: [0.401, -0.2595, 0.1415]
    yaw: -2.781
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj15
    shape: box
    size: [0.035, 0.038, 0.094]
    position: [0.2515, 0.309, 0.147]
    yaw: -1.255
    on: table
    mass: 0.085
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj16
    shape: box
    size: [0.028, 0.041, 0.088]
    position: [0.338, -0.29, 0.144]
    yaw: -2.212
    on: table
    mass: 0.195
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj17
    shape: cylinder
    radius: 0.0135
    height: 0.098
    position: [0.503, -0.1205, 0.149]
    yaw: -2.752
    on: table
    mass: 0.165
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj18
    shape: cylinder
    radius: 0.0135
    height: 0.064
    position: [0.4725, -0.2605, 0.132]
    yaw: 0.547
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj19
    shape: cylinder
    radius: 0.0175
    height: 0.094
    position: [0.412, 0.2355, 0.147]
    yaw: 0.735
    on: table
    mass: 0.075
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj20
    shape: cylinder
    radius: 0.013
    height: 0.094
    position: [0.4115, 0.18, 0.147]
    yaw: -0.214
    on: table
    mass: 0.17
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj21
    shape: cylinder
    radius: 0.0195
    height: 0.115
    position: [0.338, 0.2045, 0.1575]
    yaw: 1.456
    on: table
    mass: 0.065
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj22
    shape: box
    size: [0.027, 0.027, 0.081]
    position: [0.463, -0.1, 0.1405]
    yaw: -1.92
    on: table
    mass: 0.065
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj23
    shape: cylinder
    radius: 0.013
    height: 0.11
    position: [0.4425, -0.193, 0.155]
    yaw: -1.817
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj24
    shape: cylinder
    radius: 0.015
    height: 0.069
    position: [0.443, 0.3365, 0.1345]
    yaw: 2.703
    on: table
    mass: 0.08
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj25
    shape: box
    size: [0.027, 0.033, 0.112]
    position: [0.4885, -0.323, 0.156]
    yaw: 0.252
    on: table
    mass: 0.065
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj26
    shape: box
    size: [0.03, 0.041, 0.118]
    position: [0.473, 0.2415, 0.159]
    yaw: 1.072
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj27
    shape: cylinder
    radius: 0.0145
    height: 0.071
    position: [0.467, 0.295, 0.1355]
    yaw: 1.524
    on: table
    mass: 0.15
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj28
    shape: box
    size: [0.027, 0.041, 0.067]
    position: [0.3515, 0.2615, 0.1335]
    yaw: -2.798
    on: table
    mass: 0.125
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj29
    shape: cylinder
    radius: 0.02
    height: 0.106
    position: [0.39, -0.339, 0.153]
    yaw: -2.563
    on: table
    mass: 0.06
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj30
    shape: box
    size: [0.036, 0.038, 0.103]
    position: [0.4935, -0.052, 0.1515]
    yaw: 0.389
    on: table
    mass: 0.17
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj31
    shape: box
    size: [0.037, 0.034, 0.095]
    position: [0.3625, 0.3345, 0.1475]
    yaw: -1.79
    on: table
    mass: 0.065
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj32
    shape: cylinder
    radius: 0.016
    height: 0.061
    position: [0.398, -0.129, 0.1305]
    yaw: -0.981
    on: table
    mass: 0.085
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj33
    shape: cylinder
    radius: 0.018
    height: 0.077
    position: [0.493, 0.0955, 0.1385]
    yaw: -2.001
    on: table
    mass: 0.115
    color: [0.2, 0.7, 0.75, 1]
  - name: obj34
    shape: cylinder
    radius: 0.015
    height: 0.069
    position: [0.286, -0.3045, 0.1345]
    yaw: -2.295
    on: table
    mass: 0.17
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj35
    shape: box
    size: [0.033, 0.04, 0.065]
    position: [0.3825, -0.186, 0.1325]
    yaw: -3.104
    on: table
    mass: 0.155
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
