name: clutter_25_s6_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 6, variant 1."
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
    height: 0.098
    position: [0.39, -0.029, 0.149]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.032, 0.03, 0.102]
    position: [0.453, 0.0035, 0.151]
    yaw: 0.476
    on: table
    mass: 0.085
    color: [0.6, 0.6, 0.6, 1]
  - name: obj02
    shape: box
    size: [0.031, 0.036, 0.108]
    position: [0.404, 0.042, 0.154]
    yaw: 1.373
    on: table
    mass: 0.165
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj03
    shape: cylinder
    radius: 0.015
    height: 0.089
    position: [0.345, 0.0245, 0.1445]
    yaw: 2.271
    on: table
    mass: 0.165
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj04
    shape: box
    size: [0.033, 0.032, 0.113]
    position: [0.3155, -0.031, 0.1565]
    yaw: -3.115185307
    on: table
    mass: 0.125
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj05
    shape: box
    size: [0.032, 0.033, 0.087]
    position: [0.346, -0.0875, 0.1435]
    yaw: -2.217185307
    on: table
    mass: 0.185
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj06
    shape: box
    size: [0.029, 0.026, 0.103]
    position: [0.408, -0.099, 0.1515]
    yaw: -1.319185307
    on: table
    mass: 0.135
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj07
    shape: cylinder
    radius: 0.0175
    height: 0.11
    position: [0.46, -0.0605, 0.155]
    yaw: -0.4221853072
    on: table
    mass: 0.165
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj08
    shape: cylinder
    radius: 0.018
    height: 0.074
    position: [0.452, 0.4415, 0.137]
    yaw: -0.088
    on: table
    mass: 0.155
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj09
    shape: box
    size: [0.04, 0.028, 0.065]
    position: [0.429, -0.437, 0.1325]
    yaw: -0.392
    on: table
    mass: 0.12
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj10
    shape: cylinder
    radius: 0.0135
    height: 0.076
    position: [0.516, 0.4415, 0.138]
    yaw: 1.047
    on: table
    mass: 0.1
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj11
    shape: cylinder
    radius: 0.0155
    height: 0.071
    position: [0.497, -0.4305, 0.1355]
    yaw: 0.934
    on: table
    mass: 0.145
    color: [0.9, 0.55, 0.2, 1]
  - name: obj12
    shape: cylinder
    radius: 0.018
    height: 0.12
    position: [0.497, -0.2945, 0.16]
    yaw: 0.391
    on: table
    mass: 0.19
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj13
    shape: cylinder
    radius: 0.0165
    height: 0.11
    position: [0.471, 0.1995, 0.155]
    yaw: 0.218
    on: table
    mass: 0.16
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj14
    shape: box
    size: [0.038, 0.041, 0.089]
    position: [0.387, 0.1585, 0.1445]
    yaw: -2.564
    on: table
    mass: 0.085
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj15
    shape: cylinder
    radius: 0.018
    height: 0.069
    position: [0.308, -0.303, 0.1345]
    yaw: -1.743
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj16
    shape: cylinder
    radius: 0.02
    height: 0.081
    position: [0.3755, 0.2735, 0.1405]
    yaw: -2.161
    on: table
    mass: 0.09
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj17
    shape: cylinder
    radius: 0.0165
    height: 0.064
    position: [0.335, 0.2045, 0.132]
    yaw: -0.819
    on: table
    mass: 0.065
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj18
    shape: cylinder
    radius: 0.013
    height: 0.109
    position: [0.4195, 0.12, 0.1545]
    yaw: 0.259
    on: table
    mass: 0.19
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj19
    shape: cylinder
    radius: 0.02
    height: 0.086
    position: [0.4675, 0.1375, 0.143]
    yaw: -0.89
    on: table
    mass: 0.095
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj20
    shape: box
    size: [0.038, 0.038, 0.102]
    position: [0.2755, 0.2825, 0.151]
    yaw: 2.046
    on: table
    mass: 0.065
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj21
    shape: cylinder
    radius: 0.0205
    height: 0.068
    position: [0.495, 0.03, 0.134]
    yaw: 0.993
    on: table
    mass: 0.05
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj22
    shape: cylinder
    radius: 0.02
    height: 0.086
    position: [0.4195, -0.1455, 0.143]
    yaw: -0.211
    on: table
    mass: 0.16
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj23
    shape: cylinder
    radius: 0.02
    height: 0.071
    position: [0.394, -0.3275, 0.1355]
    yaw: -2.923
    on: table
    mass: 0.075
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj24
    shape: cylinder
    radius: 0.0165
    height: 0.078
    position: [0.3535, -0.2365, 0.139]
    yaw: -2.22
    on: table
    mass: 0.17
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj25
    shape: box
    size: [0.037, 0.036, 0.091]
    position: [0.488, 0.323, 0.1455]
    yaw: -2.674
    on: table
    mass: 0.065
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
goal:
  - (holding ?arm red)
