name: clutter_15_s11_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 15 objects, side grasps only; seed 11, variant 1."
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
    height: 0.102
    position: [0.402, -0.013, 0.151]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0185
    height: 0.086
    position: [0.465, 0.011, 0.143]
    yaw: 0.366
    on: table
    mass: 0.11
    color: [0.45, 0.3, 0.2, 1]
  - name: obj02
    shape: box
    size: [0.032, 0.039, 0.095]
    position: [0.4125, 0.054, 0.1475]
    yaw: 1.413
    on: table
    mass: 0.12
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj03
    shape: box
    size: [0.036, 0.031, 0.117]
    position: [0.352, 0.0275, 0.1585]
    yaw: 2.46
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj04
    shape: cylinder
    radius: 0.0165
    height: 0.085
    position: [0.341, -0.0365, 0.1425]
    yaw: -2.775185307
    on: table
    mass: 0.095
    color: [0.15, 0.65, 0.3, 1]
  - name: obj05
    shape: cylinder
    radius: 0.02
    height: 0.09
    position: [0.391, -0.083, 0.145]
    yaw: -1.728185307
    on: table
    mass: 0.055
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj06
    shape: box
    size: [0.034, 0.027, 0.105]
    position: [0.4535, -0.0545, 0.1525]
    yaw: -0.6811853072
    on: table
    mass: 0.11
    color: [0.6, 0.6, 0.6, 1]
  - name: obj07
    shape: box
    size: [0.037, 0.03, 0.075]
    position: [0.5125, 0.4305, 0.1375]
    yaw: 0.036
    on: table
    mass: 0.19
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj08
    shape: cylinder
    radius: 0.0135
    height: 0.069
    position: [0.479, -0.4365, 0.1345]
    yaw: 2.281
    on: table
    mass: 0.14
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj09
    shape: box
    size: [0.028, 0.03, 0.071]
    position: [0.46, 0.4235, 0.1355]
    yaw: -1.267
    on: table
    mass: 0.155
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.0205
    height: 0.08
    position: [0.4385, -0.4185, 0.14]
    yaw: 0.235
    on: table
    mass: 0.135
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj11
    shape: cylinder
    radius: 0.014
    height: 0.068
    position: [0.4875, 0.0645, 0.134]
    yaw: -2.769
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj12
    shape: cylinder
    radius: 0.0185
    height: 0.084
    position: [0.2485, -0.2395, 0.142]
    yaw: 1.073
    on: table
    mass: 0.17
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj13
    shape: cylinder
    radius: 0.016
    height: 0.097
    position: [0.3375, 0.1325, 0.1485]
    yaw: -1.818
    on: table
    mass: 0.165
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj14
    shape: box
    size: [0.041, 0.036, 0.108]
    position: [0.4715, 0.1655, 0.154]
    yaw: -1.383
    on: table
    mass: 0.125
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj15
    shape: cylinder
    radius: 0.017
    height: 0.064
    position: [0.415, 0.2975, 0.132]
    yaw: -2.295
    on: table
    mass: 0.185
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
goal:
  - (holding ?arm red)
