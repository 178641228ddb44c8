name: clutter_20_s19_v9
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 19, variant 9."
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
    height: 0.105
    position: [0.398, -0.002, 0.1525]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0195
    height: 0.1
    position: [0.443, 0.053, 0.15]
    yaw: 0.886
    on: table
    mass: 0.125
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj02
    shape: cylinder
    radius: 0.0165
    height: 0.112
    position: [0.3745, 0.0595, 0.156]
    yaw: 1.933
    on: table
    mass: 0.175
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj03
    shape: cylinder
    radius: 0.0195
    height: 0.106
    position: [0.3265, 0.0095, 0.153]
    yaw: 2.98
    on: table
    mass: 0.055
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj04
    shape: cylinder
    radius: 0.0155
    height: 0.12
    position: [0.3555, -0.054, 0.16]
    yaw: -2.256185307
    on: table
    mass: 0.145
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj05
    shape: box
    size: [0.026, 0.033, 0.099]
    position: [0.4205, -0.061, 0.1495]
    yaw: -1.208185307
    on: table
    mass: 0.175
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj06
    shape: box
    size: [0.037, 0.038, 0.108]
    position: [0.467, -0.013, 0.154]
    yaw: -0.1611853072
    on: table
    mass: 0.13
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj07
    shape: box
    size: [0.029, 0.036, 0.064]
    position: [0.442, 0.4495, 0.132]
    yaw: -1.269
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj08
    shape: cylinder
    radius: 0.0135
    height: 0.063
    position: [0.4505, -0.421, 0.1315]
    yaw: 0.825
    on: table
    mass: 0.15
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj09
    shape: cylinder
    radius: 0.0185
    height: 0.073
    position: [0.5175, 0.435, 0.1365]
    yaw: -2.616
    on: table
    mass: 0.185
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj10
    shape: box
    size: [0.035, 0.041, 0.067]
    position: [0.505, -0.4165, 0.1335]
    yaw: -1.476
    on: table
    mass: 0.195
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj11
    shape: box
    size: [0.035, 0.029, 0.112]
    position: [0.2735, -0.333, 0.156]
    yaw: 0.555
    on: table
    mass: 0.15
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj12
    shape: box
    size: [0.04, 0.031, 0.09]
    position: [0.4145, 0.292, 0.145]
    yaw: -1.866
    on: table
    mass: 0.08
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj13
    shape: box
    size: [0.025, 0.033, 0.111]
    position: [0.3395, -0.197, 0.1555]
    yaw: -2.005
    on: table
    mass: 0.115
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj14
    shape: box
    size: [0.032, 0.037, 0.103]
    position: [0.4355, -0.0995, 0.1515]
    yaw: 1.904
    on: table
    mass: 0.18
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj15
    shape: cylinder
    radius: 0.0205
    height: 0.063
    position: [0.462, -0.248, 0.1315]
    yaw: -0.585
    on: table
    mass: 0.17
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj16
    shape: box
    size: [0.042, 0.025, 0.094]
    position: [0.39, -0.2835, 0.147]
    yaw: -2.54
    on: table
    mass: 0.065
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj17
    shape: box
    size: [0.03, 0.028, 0.089]
    position: [0.368, -0.2355, 0.1445]
    yaw: 1.951
    on: table
    mass: 0.085
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj18
    shape: box
    size: [0.04, 0.03, 0.118]
    position: [0.4065, 0.2205, 0.159]
    yaw: 0.628
    on: table
    mass: 0.165
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj19
    shape: cylinder
    radius: 0.0175
    height: 0.062
    position: [0.3375, 0.3305, 0.131]
    yaw: -0.737
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj20
    shape: box
    size: [0.035, 0.034, 0.116]
    position: [0.3095, -0.283, 0.158]
    yaw: -0.241
    on: table
    mass: 0.135
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
goal:
  - (holding ?arm red)
