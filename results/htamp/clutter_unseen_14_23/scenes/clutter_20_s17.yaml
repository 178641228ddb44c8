name: clutter_20_s17
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 17."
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
    height: 0.104
    position: [0.411, 0.01, 0.152]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.035, 0.037, 0.119]
    position: [0.46, 0.0515, 0.1595]
    yaw: 0.701
    on: table
    mass: 0.125
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj02
    shape: cylinder
    radius: 0.017
    height: 0.11
    position: [0.3995, 0.075, 0.155]
    yaw: 1.748
    on: table
    mass: 0.065
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj03
    shape: cylinder
    radius: 0.019
    height: 0.086
    position: [0.3455, 0.0335, 0.143]
    yaw: 2.795
    on: table
    mass: 0.13
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj04
    shape: cylinder
    radius: 0.0145
    height: 0.09
    position: [0.3625, -0.031, 0.145]
    yaw: -2.441185307
    on: table
    mass: 0.185
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj05
    shape: cylinder
    radius: 0.0155
    height: 0.093
    position: [0.4225, -0.0545, 0.1465]
    yaw: -1.393185307
    on: table
    mass: 0.14
    color: [0.6, 0.6, 0.6, 1]
  - name: obj06
    shape: box
    size: [0.037, 0.026, 0.1]
    position: [0.472, -0.012, 0.15]
    yaw: -0.3461853072
    on: table
    mass: 0.08
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj07
    shape: cylinder
    radius: 0.018
    height: 0.065
    position: [0.441, 0.4515, 0.1325]
    yaw: 0.66
    on: table
    mass: 0.18
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj08
    shape: cylinder
    radius: 0.019
    height: 0.076
    position: [0.434, -0.4445, 0.138]
    yaw: 1.612
    on: table
    mass: 0.105
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj09
    shape: box
    size: [0.037, 0.031, 0.077]
    position: [0.511, 0.426, 0.1385]
    yaw: 0.642
    on: table
    mass: 0.2
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj10
    shape: box
    size: [0.042, 0.039, 0.068]
    position: [0.492, -0.426, 0.134]
    yaw: -1.565
    on: table
    mass: 0.195
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj11
    shape: cylinder
    radius: 0.0135
    height: 0.096
    position: [0.4005, -0.284, 0.148]
    yaw: -1.732
    on: table
    mass: 0.055
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj12
    shape: cylinder
    radius: 0.0155
    height: 0.094
    position: [0.4755, 0.311, 0.147]
    yaw: -2.345
    on: table
    mass: 0.125
    color: [0.45, 0.3, 0.2, 1]
  - name: obj13
    shape: cylinder
    radius: 0.013
    height: 0.112
    position: [0.3565, 0.3385, 0.156]
    yaw: -2.904
    on: table
    mass: 0.12
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj14
    shape: cylinder
    radius: 0.015
    height: 0.099
    position: [0.5005, 0.147, 0.1495]
    yaw: 2.452
    on: table
    mass: 0.12
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj15
    shape: box
    size: [0.039, 0.027, 0.061]
    position: [0.4555, -0.215, 0.1305]
    yaw: 2.533
    on: table
    mass: 0.1
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj16
    shape: cylinder
    radius: 0.0135
    height: 0.112
    position: [0.5045, 0.0695, 0.156]
    yaw: 2.88
    on: table
    mass: 0.18
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj17
    shape: cylinder
    radius: 0.015
    height: 0.095
    position: [0.469, -0.1145, 0.1475]
    yaw: -2.221
    on: table
    mass: 0.055
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj18
    shape: box
    size: [0.042, 0.036, 0.095]
    position: [0.2645, -0.2305, 0.1475]
    yaw: -2.421
    on: table
    mass: 0.07
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj19
    shape: cylinder
    radius: 0.021
    height: 0.072
    position: [0.326, -0.302, 0.136]
    yaw: 1.727
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj20
    shape: cylinder
    radius: 0.019
    height: 0.067
    position: [0.4755, -0.2905, 0.1335]
    yaw: -1.277
    on: table
    mass: 0.125
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
goal:
  - (holding ?arm red)
