name: clutter_15_s1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 15 objects, side grasps only; seed 1."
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
    radius: 0.0185
    height: 0.099
    position: [0.404, -0.008, 0.1495]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.017
    height: 0.116
    position: [0.4685, 0.0125, 0.158]
    yaw: 0.307
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj02
    shape: cylinder
    radius: 0.0145
    height: 0.101
    position: [0.418, 0.0545, 0.1505]
    yaw: 1.355
    on: table
    mass: 0.125
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj03
    shape: cylinder
    radius: 0.0175
    height: 0.104
    position: [0.3545, 0.037, 0.152]
    yaw: 2.402
    on: table
    mass: 0.075
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj04
    shape: box
    size: [0.035, 0.032, 0.097]
    position: [0.343, -0.0275, 0.1485]
    yaw: -2.834185307
    on: table
    mass: 0.13
    color: [0.95, 0.8, 0.15, 1]
  - name: obj05
    shape: box
    size: [0.026, 0.033, 0.11]
    position: [0.39, -0.0705, 0.155]
    yaw: -1.787185307
    on: table
    mass: 0.125
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj06
    shape: box
    size: [0.034, 0.03, 0.111]
    position: [0.453, -0.0525, 0.1555]
    yaw: -0.7401853072
    on: table
    mass: 0.2
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj07
    shape: box
    size: [0.04, 0.03, 0.062]
    position: [0.4785, 0.4375, 0.131]
    yaw: -0.496
    on: table
    mass: 0.18
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj08
    shape: box
    size: [0.032, 0.026, 0.07]
    position: [0.429, -0.4375, 0.135]
    yaw: 0.883
    on: table
    mass: 0.115
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj09
    shape: cylinder
    radius: 0.019
    height: 0.07
    position: [0.424, 0.4155, 0.135]
    yaw: 3.092
    on: table
    mass: 0.085
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj10
    shape: cylinder
    radius: 0.0155
    height: 0.072
    position: [0.4885, -0.418, 0.136]
    yaw: 0.081
    on: table
    mass: 0.09
    color: [0.95, 0.8, 0.15, 1]
  - name: obj11
    shape: box
    size: [0.032, 0.028, 0.114]
    position: [0.481, -0.2495, 0.157]
    yaw: -0.17
    on: table
    mass: 0.13
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj12
    shape: box
    size: [0.025, 0.034, 0.098]
    position: [0.416, -0.333, 0.149]
    yaw: -2.281
    on: table
    mass: 0.16
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj13
    shape: box
    size: [0.03, 0.038, 0.075]
    position: [0.3955, 0.1735, 0.1375]
    yaw: 0.912
    on: table
    mass: 0.15
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj14
    shape: cylinder
    radius: 0.017
    height: 0.118
    position: [0.2925, 0.2985, 0.159]
    yaw: 2.767
    on: table
    mass: 0.16
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj15
    shape: cylinder
    radius: 0.0185
    height: 0.095
    position: [0.3905, 0.234, 0.1475]
    yaw: 0.817
    on: table
    mass: 0.175
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
goal:
  - (holding ?arm red)
