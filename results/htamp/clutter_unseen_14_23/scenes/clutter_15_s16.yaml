name: clutter_15_s16
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 15 objects, side grasps only; seed 16."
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
    radius: 0.019
    height: 0.107
    position: [0.418, 0.023, 0.1535]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.039, 0.029, 0.114]
    position: [0.487, 0.0235, 0.157]
    yaw: 0.009
    on: table
    mass: 0.165
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj02
    shape: box
    size: [0.04, 0.031, 0.091]
    position: [0.452, 0.083, 0.1455]
    yaw: 1.056
    on: table
    mass: 0.155
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj03
    shape: box
    size: [0.038, 0.035, 0.102]
    position: [0.3835, 0.0815, 0.151]
    yaw: 2.103
    on: table
    mass: 0.075
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj04
    shape: cylinder
    radius: 0.016
    height: 0.088
    position: [0.3575, 0.0225, 0.144]
    yaw: -3.133185307
    on: table
    mass: 0.075
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj05
    shape: box
    size: [0.027, 0.025, 0.099]
    position: [0.3895, -0.0275, 0.1495]
    yaw: -2.086185307
    on: table
    mass: 0.055
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj06
    shape: cylinder
    radius: 0.019
    height: 0.099
    position: [0.4535, -0.037, 0.1495]
    yaw: -1.038185307
    on: table
    mass: 0.075
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj07
    shape: box
    size: [0.033, 0.029, 0.061]
    position: [0.47, 0.436, 0.1305]
    yaw: 0.293
    on: table
    mass: 0.085
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj08
    shape: box
    size: [0.039, 0.035, 0.071]
    position: [0.4215, -0.434, 0.1355]
    yaw: -3.101
    on: table
    mass: 0.06
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj09
    shape: cylinder
    radius: 0.014
    height: 0.065
    position: [0.431, 0.4145, 0.1325]
    yaw: 1.557
    on: table
    mass: 0.11
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj10
    shape: box
    size: [0.036, 0.04, 0.075]
    position: [0.507, -0.425, 0.1375]
    yaw: -1.748
    on: table
    mass: 0.195
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj11
    shape: cylinder
    radius: 0.0155
    height: 0.105
    position: [0.4905, 0.1385, 0.1525]
    yaw: 2.115
    on: table
    mass: 0.06
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj12
    shape: box
    size: [0.026, 0.038, 0.102]
    position: [0.4375, -0.166, 0.151]
    yaw: 1.602
    on: table
    mass: 0.165
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj13
    shape: cylinder
    radius: 0.0175
    height: 0.063
    position: [0.2395, -0.141, 0.1315]
    yaw: -0.854
    on: table
    mass: 0.145
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj14
    shape: box
    size: [0.035, 0.035, 0.077]
    position: [0.399, -0.285, 0.1385]
    yaw: 1.192
    on: table
    mass: 0.165
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj15
    shape: cylinder
    radius: 0.0205
    height: 0.09
    position: [0.25, 0.339, 0.145]
    yaw: -3.001
    on: table
    mass: 0.095
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
goal:
  - (holding ?arm red)
