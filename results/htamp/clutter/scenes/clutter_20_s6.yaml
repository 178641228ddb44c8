name: clutter_20_s6_v3
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 6, variant 3."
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
    position: [0.414, 0.002, 0.1495]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.031, 0.029, 0.088]
    position: [0.484, 0.005, 0.144]
    yaw: 0.044
    on: table
    mass: 0.065
    color: [0.2, 0.45, 0.85, 1]
    features: [light]
  - name: obj02
    shape: cylinder
    radius: 0.018
    height: 0.105
    position: [0.4465, 0.065, 0.1525]
    yaw: 1.091
    on: table
    mass: 0.145
    color: [0.55, 0.35, 0.75, 1]
  - name: obj03
    shape: cylinder
    radius: 0.0195
    height: 0.116
    position: [0.376, 0.0615, 0.158]
    yaw: 2.139
    on: table
    mass: 0.11
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj04
    shape: box
    size: [0.035, 0.038, 0.116]
    position: [0.3495, -0.001, 0.158]
    yaw: -3.097185307
    on: table
    mass: 0.12
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj05
    shape: box
    size: [0.028, 0.037, 0.12]
    position: [0.383, -0.058, 0.16]
    yaw: -2.050185307
    on: table
    mass: 0.15
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj06
    shape: box
    size: [0.038, 0.035, 0.104]
    position: [0.4505, -0.055, 0.152]
    yaw: -1.003185307
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj07
    shape: cylinder
    radius: 0.0165
    height: 0.067
    position: [0.4305, 0.4305, 0.1335]
    yaw: -1.744
    on: table
    mass: 0.075
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj08
    shape: box
    size: [0.04, 0.031, 0.075]
    position: [0.442, -0.419, 0.1375]
    yaw: 3.134
    on: table
    mass: 0.175
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj09
    shape: cylinder
    radius: 0.013
    height: 0.079
    position: [0.51, 0.4115, 0.1395]
    yaw: 1.055
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj10
    shape: cylinder
    radius: 0.0175
    height: 0.067
    position: [0.5025, -0.4365, 0.1335]
    yaw: -1.355
    on: table
    mass: 0.195
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj11
    shape: cylinder
    radius: 0.0175
    height: 0.078
    position: [0.4095, 0.2475, 0.139]
    yaw: 1.952
    on: table
    mass: 0.19
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj12
    shape: box
    size: [0.034, 0.04, 0.061]
    position: [0.4625, 0.161, 0.1305]
    yaw: -1.479
    on: table
    mass: 0.105
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj13
    shape: box
    size: [0.032, 0.032, 0.117]
    position: [0.467, -0.203, 0.1585]
    yaw: -2.391
    on: table
    mass: 0.15
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj14
    shape: box
    size: [0.042, 0.04, 0.079]
    position: [0.492, 0.3015, 0.1395]
    yaw: 0.264
    on: table
    mass: 0.09
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj15
    shape: cylinder
    radius: 0.02
    height: 0.113
    position: [0.244, -0.335, 0.1565]
    yaw: 1.077
    on: table
    mass: 0.1
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj16
    shape: cylinder
    radius: 0.016
    height: 0.095
    position: [0.478, 0.2235, 0.1475]
    yaw: 2.561
    on: table
    mass: 0.09
    color: [0.45, 0.3, 0.2, 1]
  - name: obj17
    shape: box
    size: [0.027, 0.035, 0.077]
    position: [0.3905, -0.246, 0.1385]
    yaw: 1.674
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
  - name: obj18
    shape: box
    size: [0.031, 0.037, 0.117]
    position: [0.4375, -0.2865, 0.1585]
    yaw: -1.868
    on: table
    mass: 0.08
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj19
    shape: box
    size: [0.039, 0.034, 0.096]
    position: [0.477, -0.119, 0.148]
    yaw: 1.326
    on: table
    mass: 0.135
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj20
    shape: cylinder
    radius: 0.016
    height: 0.1
    position: [0.362, 0.221, 0.15]
    yaw: 2.826
    on: table
    mass: 0.13
    color: [0.15, 0.65, 0.3, 1]
goal:
  - (holding ?arm red)
