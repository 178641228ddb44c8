name: clutter_20_s8_v3
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 8, variant 3."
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
    height: 0.101
    position: [0.419, 0.008, 0.1505]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.026, 0.029, 0.1]
    position: [0.4695, 0.038, 0.15]
    yaw: 0.533
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj02
    shape: box
    size: [0.034, 0.03, 0.103]
    position: [0.4185, 0.0775, 0.1515]
    yaw: 1.58
    on: table
    mass: 0.15
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj03
    shape: box
    size: [0.03, 0.039, 0.107]
    position: [0.3625, 0.04, 0.1535]
    yaw: 2.628
    on: table
    mass: 0.105
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj04
    shape: cylinder
    radius: 0.015
    height: 0.106
    position: [0.362, -0.0255, 0.153]
    yaw: -2.608185307
    on: table
    mass: 0.145
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj05
    shape: cylinder
    radius: 0.0165
    height: 0.095
    position: [0.4195, -0.058, 0.1475]
    yaw: -1.561185307
    on: table
    mass: 0.165
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj06
    shape: cylinder
    radius: 0.016
    height: 0.088
    position: [0.473, -0.0225, 0.144]
    yaw: -0.5141853072
    on: table
    mass: 0.155
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj07
    shape: box
    size: [0.042, 0.031, 0.064]
    position: [0.49, 0.425, 0.132]
    yaw: 1.542
    on: table
    mass: 0.135
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj08
    shape: box
    size: [0.039, 0.029, 0.069]
    position: [0.4405, -0.428, 0.1345]
    yaw: -1.067
    on: table
    mass: 0.14
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj09
    shape: cylinder
    radius: 0.0145
    height: 0.075
    position: [0.421, 0.4325, 0.1375]
    yaw: 2.65
    on: table
    mass: 0.175
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj10
    shape: box
    size: [0.025, 0.034, 0.067]
    position: [0.496, -0.448, 0.1335]
    yaw: 2.761
    on: table
    mass: 0.105
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj11
    shape: box
    size: [0.036, 0.04, 0.106]
    position: [0.468, 0.3045, 0.153]
    yaw: -0.279
    on: table
    mass: 0.165
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj12
    shape: box
    size: [0.035, 0.042, 0.086]
    position: [0.463, -0.099, 0.143]
    yaw: -0.537
    on: table
    mass: 0.15
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj13
    shape: cylinder
    radius: 0.019
    height: 0.112
    position: [0.34, -0.227, 0.156]
    yaw: -2.324
    on: table
    mass: 0.145
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj14
    shape: cylinder
    radius: 0.0195
    height: 0.105
    position: [0.367, 0.1615, 0.1525]
    yaw: 1.439
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj15
    shape: cylinder
    radius: 0.0195
    height: 0.088
    position: [0.473, 0.143, 0.144]
    yaw: -3
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj16
    shape: cylinder
    radius: 0.0125
    height: 0.096
    position: [0.4435, -0.331, 0.148]
    yaw: 2.436
    on: table
    mass: 0.18
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj17
    shape: cylinder
    radius: 0.0125
    height: 0.07
    position: [0.462, -0.2375, 0.135]
    yaw: -0.396
    on: table
    mass: 0.19
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj18
    shape: cylinder
    radius: 0.0195
    height: 0.089
    position: [0.354, -0.3185, 0.1445]
    yaw: -3.019
    on: table
    mass: 0.165
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj19
    shape: cylinder
    radius: 0.016
    height: 0.082
    position: [0.3685, -0.1565, 0.141]
    yaw: 2.451
    on: table
    mass: 0.195
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj20
    shape: box
    size: [0.031, 0.041, 0.066]
    position: [0.486, -0.3305, 0.133]
    yaw: -2.799
    on: table
    mass: 0.06
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
goal:
  - (holding ?arm red)
