name: clutter_35_s5_v12
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 5, variant 12."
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
    position: [0.408, -0.003, 0.1505]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0135
    height: 0.096
    position: [0.465, 0.037, 0.148]
    yaw: 0.61
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj02
    shape: box
    size: [0.035, 0.035, 0.1]
    position: [0.413, 0.0725, 0.15]
    yaw: 1.507
    on: table
    mass: 0.115
    color: [0.95, 0.8, 0.15, 1]
  - name: obj03
    shape: cylinder
    radius: 0.013
    height: 0.105
    position: [0.3525, 0.047, 0.1525]
    yaw: 2.405
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj04
    shape: box
    size: [0.028, 0.031, 0.109]
    position: [0.3335, -0.015, 0.1545]
    yaw: -2.980185307
    on: table
    mass: 0.085
    color: [0.9, 0.55, 0.2, 1]
  - name: obj05
    shape: cylinder
    radius: 0.0125
    height: 0.09
    position: [0.374, -0.063, 0.145]
    yaw: -2.083185307
    on: table
    mass: 0.075
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj06
    shape: box
    size: [0.026, 0.035, 0.089]
    position: [0.434, -0.0675, 0.1445]
    yaw: -1.185185307
    on: table
    mass: 0.11
    color: [0.9, 0.55, 0.2, 1]
  - name: obj07
    shape: box
    size: [0.028, 0.031, 0.092]
    position: [0.478, -0.0235, 0.146]
    yaw: -0.2881853072
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj08
    shape: cylinder
    radius: 0.02
    height: 0.071
    position: [0.4695, 0.4395, 0.1355]
    yaw: -2.332
    on: table
    mass: 0.15
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj09
    shape: cylinder
    radius: 0.0185
    height: 0.08
    position: [0.474, -0.4325, 0.14]
    yaw: -1.993
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
  - name: obj10
    shape: cylinder
    radius: 0.0135
    height: 0.061
    position: [0.515, 0.416, 0.1305]
    yaw: -1.274
    on: table
    mass: 0.115
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj11
    shape: box
    size: [0.042, 0.031, 0.065]
    position: [0.42, -0.4175, 0.1325]
    yaw: 1.608
    on: table
    mass: 0.085
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj12
    shape: box
    size: [0.026, 0.033, 0.079]
    position: [0.4185, 0.4165, 0.1395]
    yaw: 1.451
    on: table
    mass: 0.075
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj13
    shape: box
    size: [0.04, 0.028, 0.072]
    position: [0.519, -0.4235, 0.136]
    yaw: -1.24
    on: table
    mass: 0.195
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj14
    shape: box
    size: [0.039, 0.032, 0.078]
    position: [0.4505, -0.1425, 0.139]
    yaw: -1.298
    on: table
    mass: 0.2
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj15
    shape: box
    size: [0.038, 0.032, 0.075]
    position: [0.345, -0.302, 0.1375]
    yaw: 1.2
    on: table
    mass: 0.18
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj16
    shape: box
    size: [0.029, 0.027, 0.095]
    position: [0.3365, 0.2615, 0.1475]
    yaw: 0.361
    on: table
    mass: 0.115
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj17
    shape: cylinder
    radius: 0.018
    height: 0.115
    position: [0.301, 0.3345, 0.1575]
    yaw: 1.908
    on: table
    mass: 0.085
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj18
    shape: box
    size: [0.025, 0.032, 0.112]
    position: [0.457, 0.2895, 0.156]
    yaw: -2.368
    on: table
    mass: 0.115
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj19
    shape: box
    size: [0.031, 0.025, 0.067]
    position: [0.4785, -0.2275, 0.1335]
    yaw: 0.53
    on: table
    mass: 0.095
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj20
    shape: cylinder
    radius: 0.016
    height: 0.116
    position: [0.429, 0.1325, 0.158]
    yaw: -0.152
    on: table
    mass: 0.17
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj21
    shape: box
    size: [0.029, 0.033, 0.098]
    position: [0.43, -0.2325, 0.149]
    yaw: 2.968
    on: table
    mass: 0.17
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj22
    shape: box
    size: [0.026, 0.033, 0.073]
    position: [0.427, -0.339, 0.1365]
    yaw: 0.728
    on: table
    mass: 0.06
    color: [0.6, 0.6, 0.6, 1]
    features: [light]
  - name: obj23
    shape: box
    size: [0.04, 0.041, 0.069]
    position: [0.4125, 0.2415, 0.1345]
    yaw: -0.766
    on: table
    mass: 0.195
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj24
    shape: box
    size: [0.027, 0.026, 0.082]
    position: [0.3515, 0.3135, 0.141]
    yaw: -2.701
    on: table
    mass: 0.16
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj25
    shape: cylinder
    radius: 0.0185
    height: 0.116
    position: [0.3685, 0.194, 0.158]
    yaw: -2.957
    on: table
    mass: 0.135
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj26
    shape: box
    size: [0.029, 0.037, 0.07]
    position: [0.37, -0.2295, 0.135]
    yaw: -2.018
    on: table
    mass: 0.06
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj27
    shape: cylinder
    radius: 0.0185
    height: 0.104
    position: [0.2435, -0.307, 0.152]
    yaw: 1.136
    on: table
    mass: 0.055
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj28
    shape: box
    size: [0.027, 0.04, 0.111]
    position: [0.49, -0.304, 0.1555]
    yaw: 0.38
    on: table
    mass: 0.15
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj29
    shape: box
    size: [0.025, 0.027, 0.101]
    position: [0.2575, 0.294, 0.1505]
    yaw: -1.671
    on: table
    mass: 0.1
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj30
    shape: box
    size: [0.04, 0.027, 0.068]
    position: [0.4855, 0.1805, 0.134]
    yaw: -1.054
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj31
    shape: cylinder
    radius: 0.017
    height: 0.102
    position: [0.435, 0.33, 0.151]
    yaw: -2.399
    on: table
    mass: 0.165
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj32
    shape: box
    size: [0.037, 0.026, 0.103]
    position: [0.287, 0.2555, 0.1515]
    yaw: 3.062
    on: table
    mass: 0.155
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj33
    shape: box
    size: [0.039, 0.038, 0.115]
    position: [0.4825, 0.235, 0.1575]
    yaw: -0.012
    on: table
    mass: 0.05
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj34
    shape: cylinder
    radius: 0.0125
    height: 0.09
    position: [0.471, 0.0985, 0.145]
    yaw: 0.712
    on: table
    mass: 0.195
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj35
    shape: cylinder
    radius: 0.021
    height: 0.109
    position: [0.2985, -0.3335, 0.1545]
    yaw: 1.394
    on: table
    mass: 0.175
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
