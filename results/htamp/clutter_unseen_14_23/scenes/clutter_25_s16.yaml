name: clutter_25_s16_v4
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 16, variant 4."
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
    height: 0.104
    position: [0.387, 0.002, 0.152]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.031, 0.027, 0.114]
    position: [0.444, 0.0375, 0.157]
    yaw: 0.557
    on: table
    mass: 0.055
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj02
    shape: box
    size: [0.034, 0.026, 0.104]
    position: [0.395, 0.07, 0.152]
    yaw: 1.454
    on: table
    mass: 0.17
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj03
    shape: cylinder
    radius: 0.0175
    height: 0.095
    position: [0.338, 0.0515, 0.1475]
    yaw: 2.352
    on: table
    mass: 0.11
    color: [0.2, 0.45, 0.85, 1]
  - name: obj04
    shape: cylinder
    radius: 0.016
    height: 0.107
    position: [0.323, -0.005, 0.1535]
    yaw: -3.033185307
    on: table
    mass: 0.065
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj05
    shape: cylinder
    radius: 0.0165
    height: 0.103
    position: [0.349, -0.058, 0.1515]
    yaw: -2.136185307
    on: table
    mass: 0.19
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj06
    shape: cylinder
    radius: 0.015
    height: 0.109
    position: [0.4095, -0.0635, 0.1545]
    yaw: -1.238185307
    on: table
    mass: 0.17
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj07
    shape: cylinder
    radius: 0.016
    height: 0.101
    position: [0.454, -0.022, 0.1505]
    yaw: -0.3411853072
    on: table
    mass: 0.055
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj08
    shape: cylinder
    radius: 0.0135
    height: 0.067
    position: [0.449, 0.4215, 0.1335]
    yaw: 0.311
    on: table
    mass: 0.135
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj09
    shape: cylinder
    radius: 0.019
    height: 0.068
    position: [0.481, -0.4345, 0.134]
    yaw: -2.932
    on: table
    mass: 0.195
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj10
    shape: box
    size: [0.04, 0.038, 0.063]
    position: [0.4985, 0.443, 0.1315]
    yaw: 2.095
    on: table
    mass: 0.115
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj11
    shape: cylinder
    radius: 0.019
    height: 0.074
    position: [0.434, -0.445, 0.137]
    yaw: 2.212
    on: table
    mass: 0.165
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj12
    shape: cylinder
    radius: 0.02
    height: 0.107
    position: [0.2535, -0.2925, 0.1535]
    yaw: 2.412
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj13
    shape: cylinder
    radius: 0.0125
    height: 0.105
    position: [0.2765, 0.2435, 0.1525]
    yaw: -0.793
    on: table
    mass: 0.09
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj14
    shape: box
    size: [0.031, 0.038, 0.072]
    position: [0.4175, -0.231, 0.136]
    yaw: 1.322
    on: table
    mass: 0.105
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj15
    shape: cylinder
    radius: 0.0125
    height: 0.063
    position: [0.3455, -0.287, 0.1315]
    yaw: -1.315
    on: table
    mass: 0.16
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj16
    shape: box
    size: [0.027, 0.034, 0.094]
    position: [0.49, -0.2295, 0.147]
    yaw: 1.934
    on: table
    mass: 0.065
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj17
    shape: cylinder
    radius: 0.02
    height: 0.11
    position: [0.304, 0.313, 0.155]
    yaw: -2.202
    on: table
    mass: 0.06
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj18
    shape: box
    size: [0.029, 0.025, 0.088]
    position: [0.4805, -0.3005, 0.144]
    yaw: 1.107
    on: table
    mass: 0.095
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj19
    shape: cylinder
    radius: 0.014
    height: 0.1
    position: [0.3875, 0.1165, 0.15]
    yaw: 1.305
    on: table
    mass: 0.09
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj20
    shape: box
    size: [0.027, 0.039, 0.109]
    position: [0.301, -0.324, 0.1545]
    yaw: 1.213
    on: table
    mass: 0.175
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj21
    shape: box
    size: [0.037, 0.035, 0.118]
    position: [0.401, -0.133, 0.159]
    yaw: 1.518
    on: table
    mass: 0.075
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj22
    shape: cylinder
    radius: 0.0175
    height: 0.1
    position: [0.421, 0.238, 0.15]
    yaw: 1.03
    on: table
    mass: 0.195
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj23
    shape: cylinder
    radius: 0.0155
    height: 0.109
    position: [0.3625, 0.247, 0.1545]
    yaw: 2.18
    on: table
    mass: 0.055
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj24
    shape: cylinder
    radius: 0.017
    height: 0.11
    position: [0.5, 0.116, 0.155]
    yaw: 1.208
    on: table
    mass: 0.105
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj25
    shape: box
    size: [0.028, 0.032, 0.116]
    position: [0.495, -0.1185, 0.158]
    yaw: -2.888
    on: table
    mass: 0.08
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
goal:
  - (holding ?arm red)
