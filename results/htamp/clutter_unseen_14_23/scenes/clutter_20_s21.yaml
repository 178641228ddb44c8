name: clutter_20_s21_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 21, variant 1."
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
    height: 0.096
    position: [0.415, -0.001, 0.148]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.029, 0.035, 0.099]
    position: [0.4735, 0.033, 0.1495]
    yaw: 0.527
    on: table
    mass: 0.17
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj02
    shape: box
    size: [0.025, 0.033, 0.111]
    position: [0.415, 0.0635, 0.1555]
    yaw: 1.574
    on: table
    mass: 0.115
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj03
    shape: cylinder
    radius: 0.0165
    height: 0.118
    position: [0.361, 0.03, 0.159]
    yaw: 2.621
    on: table
    mass: 0.075
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj04
    shape: box
    size: [0.03, 0.028, 0.111]
    position: [0.3615, -0.032, 0.1555]
    yaw: -2.615185307
    on: table
    mass: 0.125
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj05
    shape: box
    size: [0.028, 0.037, 0.099]
    position: [0.415, -0.064, 0.1495]
    yaw: -1.567185307
    on: table
    mass: 0.08
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj06
    shape: cylinder
    radius: 0.015
    height: 0.091
    position: [0.4685, -0.032, 0.1455]
    yaw: -0.5201853072
    on: table
    mass: 0.115
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj07
    shape: cylinder
    radius: 0.014
    height: 0.08
    position: [0.464, 0.453, 0.14]
    yaw: -1.44
    on: table
    mass: 0.095
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj08
    shape: box
    size: [0.036, 0.03, 0.071]
    position: [0.4435, -0.4195, 0.1355]
    yaw: -1.301
    on: table
    mass: 0.095
    color: [0.55, 0.35, 0.75, 1]
  - name: obj09
    shape: cylinder
    radius: 0.0175
    height: 0.073
    position: [0.5145, 0.431, 0.1365]
    yaw: 2.168
    on: table
    mass: 0.145
    color: [0.15, 0.65, 0.3, 1]
  - name: obj10
    shape: cylinder
    radius: 0.014
    height: 0.063
    position: [0.5185, -0.4155, 0.1315]
    yaw: -2.227
    on: table
    mass: 0.2
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj11
    shape: box
    size: [0.038, 0.026, 0.062]
    position: [0.3975, 0.15, 0.131]
    yaw: 3.119
    on: table
    mass: 0.17
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj12
    shape: box
    size: [0.026, 0.042, 0.085]
    position: [0.3845, -0.1275, 0.1425]
    yaw: 2.98
    on: table
    mass: 0.13
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj13
    shape: cylinder
    radius: 0.0195
    height: 0.09
    position: [0.3135, -0.143, 0.145]
    yaw: -0.027
    on: table
    mass: 0.16
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj14
    shape: cylinder
    radius: 0.02
    height: 0.084
    position: [0.472, -0.0795, 0.142]
    yaw: -0.52
    on: table
    mass: 0.075
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj15
    shape: cylinder
    radius: 0.016
    height: 0.073
    position: [0.3815, 0.2685, 0.1365]
    yaw: -0.24
    on: table
    mass: 0.175
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj16
    shape: cylinder
    radius: 0.015
    height: 0.102
    position: [0.49, -0.161, 0.151]
    yaw: 1.962
    on: table
    mass: 0.13
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj17
    shape: box
    size: [0.031, 0.034, 0.089]
    position: [0.441, 0.3075, 0.1445]
    yaw: 0.803
    on: table
    mass: 0.1
    color: [0.45, 0.3, 0.2, 1]
  - name: obj18
    shape: box
    size: [0.032, 0.036, 0.109]
    position: [0.366, -0.2555, 0.1545]
    yaw: 0.266
    on: table
    mass: 0.185
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj19
    shape: cylinder
    radius: 0.016
    height: 0.061
    position: [0.303, 0.218, 0.1305]
    yaw: -2.232
    on: table
    mass: 0.06
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj20
    shape: cylinder
    radius: 0.02
    height: 0.074
    position: [0.413, -0.201, 0.137]
    yaw: 1.54
    on: table
    mass: 0.12
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
goal:
  - (holding ?arm red)
