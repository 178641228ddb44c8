name: clutter_20_s18_v3
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 18, variant 3."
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
    radius: 0.0205
    height: 0.103
    position: [0.398, -0.03, 0.1515]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.039, 0.032, 0.096]
    position: [0.4545, -0.0065, 0.148]
    yaw: 0.393
    on: table
    mass: 0.105
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj02
    shape: cylinder
    radius: 0.018
    height: 0.103
    position: [0.406, 0.03, 0.1515]
    yaw: 1.44
    on: table
    mass: 0.19
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj03
    shape: cylinder
    radius: 0.013
    height: 0.119
    position: [0.355, 0.003, 0.1595]
    yaw: 2.487
    on: table
    mass: 0.1
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj04
    shape: cylinder
    radius: 0.0185
    height: 0.097
    position: [0.343, -0.053, 0.1485]
    yaw: -2.749185307
    on: table
    mass: 0.135
    color: [0.95, 0.8, 0.15, 1]
  - name: obj05
    shape: box
    size: [0.035, 0.026, 0.1]
    position: [0.3905, -0.087, 0.15]
    yaw: -1.702185307
    on: table
    mass: 0.18
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj06
    shape: cylinder
    radius: 0.0195
    height: 0.1
    position: [0.447, -0.0675, 0.15]
    yaw: -0.6541853072
    on: table
    mass: 0.075
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj07
    shape: box
    size: [0.026, 0.036, 0.067]
    position: [0.509, 0.441, 0.1335]
    yaw: 1.877
    on: table
    mass: 0.2
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj08
    shape: cylinder
    radius: 0.014
    height: 0.061
    position: [0.433, -0.429, 0.1305]
    yaw: -2.229
    on: table
    mass: 0.05
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj09
    shape: box
    size: [0.036, 0.026, 0.062]
    position: [0.4525, 0.425, 0.131]
    yaw: -2.342
    on: table
    mass: 0.195
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.0125
    height: 0.075
    position: [0.4995, -0.4515, 0.1375]
    yaw: -2.495
    on: table
    mass: 0.08
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj11
    shape: cylinder
    radius: 0.015
    height: 0.091
    position: [0.3435, 0.1465, 0.1455]
    yaw: -1.94
    on: table
    mass: 0.155
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj12
    shape: box
    size: [0.037, 0.039, 0.098]
    position: [0.4215, 0.1855, 0.149]
    yaw: 3.002
    on: table
    mass: 0.165
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj13
    shape: box
    size: [0.04, 0.037, 0.1]
    position: [0.496, -0.304, 0.15]
    yaw: 1.621
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj14
    shape: cylinder
    radius: 0.014
    height: 0.074
    position: [0.299, 0.227, 0.137]
    yaw: -2.798
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj15
    shape: cylinder
    radius: 0.016
    height: 0.086
    position: [0.3735, 0.0805, 0.143]
    yaw: -2.381
    on: table
    mass: 0.145
    color: [0.9, 0.55, 0.2, 1]
  - name: obj16
    shape: box
    size: [0.034, 0.034, 0.105]
    position: [0.2675, -0.2795, 0.1525]
    yaw: 0.363
    on: table
    mass: 0.1
    color: [0.15, 0.65, 0.3, 1]
  - name: obj17
    shape: box
    size: [0.03, 0.031, 0.111]
    position: [0.247, 0.302, 0.1555]
    yaw: 2.508
    on: table
    mass: 0.06
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj18
    shape: box
    size: [0.033, 0.027, 0.085]
    position: [0.3665, 0.214, 0.1425]
    yaw: 2.324
    on: table
    mass: 0.11
    color: [0.15, 0.65, 0.3, 1]
  - name: obj19
    shape: cylinder
    radius: 0.017
    height: 0.116
    position: [0.4895, -0.165, 0.158]
    yaw: 1.386
    on: table
    mass: 0.12
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj20
    shape: cylinder
    radius: 0.014
    height: 0.12
    position: [0.415, 0.1375, 0.16]
    yaw: 0.474
    on: table
    mass: 0.065
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
goal:
  - (holding ?arm red)
