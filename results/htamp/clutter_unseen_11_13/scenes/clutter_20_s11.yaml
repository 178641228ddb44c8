name: clutter_20_s11
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 11."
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
    radius: 0.018
    height: 0.095
    position: [0.42, 0.027, 0.1475]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.039, 0.028, 0.111]
    position: [0.4765, 0.06, 0.1555]
    yaw: 0.528
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj02
    shape: cylinder
    radius: 0.0195
    height: 0.115
    position: [0.4195, 0.095, 0.1575]
    yaw: 1.575
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj03
    shape: cylinder
    radius: 0.0185
    height: 0.099
    position: [0.357, 0.063, 0.1495]
    yaw: 2.622
    on: table
    mass: 0.145
    color: [0.15, 0.65, 0.3, 1]
  - name: obj04
    shape: box
    size: [0.035, 0.038, 0.109]
    position: [0.3635, -0.006, 0.1545]
    yaw: -2.613185307
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj05
    shape: box
    size: [0.036, 0.028, 0.117]
    position: [0.4205, -0.0405, 0.1585]
    yaw: -1.566185307
    on: table
    mass: 0.15
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj06
    shape: cylinder
    radius: 0.013
    height: 0.104
    position: [0.475, -0.0045, 0.152]
    yaw: -0.5191853072
    on: table
    mass: 0.19
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj07
    shape: box
    size: [0.027, 0.025, 0.067]
    position: [0.509, 0.4515, 0.1335]
    yaw: -1.62
    on: table
    mass: 0.125
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj08
    shape: cylinder
    radius: 0.0175
    height: 0.077
    position: [0.419, -0.446, 0.1385]
    yaw: 1.569
    on: table
    mass: 0.115
    color: [0.2, 0.7, 0.75, 1]
  - name: obj09
    shape: box
    size: [0.035, 0.035, 0.064]
    position: [0.4625, 0.43, 0.132]
    yaw: -1.024
    on: table
    mass: 0.17
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.0195
    height: 0.071
    position: [0.465, -0.42, 0.1355]
    yaw: -1.306
    on: table
    mass: 0.1
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj11
    shape: box
    size: [0.03, 0.034, 0.072]
    position: [0.303, 0.309, 0.136]
    yaw: 2.329
    on: table
    mass: 0.14
    color: [0.15, 0.65, 0.3, 1]
  - name: obj12
    shape: box
    size: [0.029, 0.031, 0.077]
    position: [0.407, 0.227, 0.1385]
    yaw: 1.726
    on: table
    mass: 0.16
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj13
    shape: box
    size: [0.027, 0.027, 0.085]
    position: [0.478, 0.2555, 0.1425]
    yaw: -0.444
    on: table
    mass: 0.09
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj14
    shape: cylinder
    radius: 0.016
    height: 0.088
    position: [0.4185, -0.26, 0.144]
    yaw: -0.661
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
  - name: obj15
    shape: box
    size: [0.035, 0.029, 0.061]
    position: [0.3795, -0.3125, 0.1305]
    yaw: 0.928
    on: table
    mass: 0.065
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj16
    shape: box
    size: [0.037, 0.041, 0.102]
    position: [0.4585, -0.188, 0.151]
    yaw: -0.436
    on: table
    mass: 0.07
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj17
    shape: cylinder
    radius: 0.019
    height: 0.105
    position: [0.346, -0.2235, 0.1525]
    yaw: 1.913
    on: table
    mass: 0.16
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj18
    shape: cylinder
    radius: 0.0185
    height: 0.082
    position: [0.2565, -0.2395, 0.141]
    yaw: 1.048
    on: table
    mass: 0.17
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj19
    shape: box
    size: [0.042, 0.036, 0.085]
    position: [0.246, -0.314, 0.1425]
    yaw: 1.759
    on: table
    mass: 0.135
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj20
    shape: cylinder
    radius: 0.0185
    height: 0.077
    position: [0.4205, -0.104, 0.1385]
    yaw: -2.401
    on: table
    mass: 0.16
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
goal:
  - (holding ?arm red)
