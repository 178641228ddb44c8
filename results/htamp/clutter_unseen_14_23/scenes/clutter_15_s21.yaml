name: clutter_15_s21_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 15 objects, side grasps only; seed 21, variant 1."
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
    height: 0.101
    position: [0.395, 0.001, 0.1505]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.016
    height: 0.117
    position: [0.4395, 0.041, 0.1585]
    yaw: 0.736
    on: table
    mass: 0.08
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj02
    shape: box
    size: [0.034, 0.035, 0.091]
    position: [0.3815, 0.064, 0.1455]
    yaw: 1.783
    on: table
    mass: 0.08
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj03
    shape: cylinder
    radius: 0.0195
    height: 0.087
    position: [0.331, 0.0215, 0.1435]
    yaw: 2.831
    on: table
    mass: 0.1
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj04
    shape: box
    size: [0.034, 0.027, 0.105]
    position: [0.3505, -0.0395, 0.1525]
    yaw: -2.405185307
    on: table
    mass: 0.13
    color: [0.95, 0.8, 0.15, 1]
  - name: obj05
    shape: box
    size: [0.037, 0.027, 0.116]
    position: [0.4085, -0.062, 0.158]
    yaw: -1.358185307
    on: table
    mass: 0.16
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj06
    shape: cylinder
    radius: 0.019
    height: 0.1
    position: [0.4585, -0.0195, 0.15]
    yaw: -0.3111853072
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj07
    shape: box
    size: [0.032, 0.028, 0.069]
    position: [0.5055, 0.429, 0.1345]
    yaw: 0.701
    on: table
    mass: 0.17
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj08
    shape: box
    size: [0.03, 0.034, 0.072]
    position: [0.436, -0.426, 0.136]
    yaw: -1.212
    on: table
    mass: 0.1
    color: [0.15, 0.65, 0.3, 1]
  - name: obj09
    shape: box
    size: [0.03, 0.029, 0.072]
    position: [0.454, 0.425, 0.136]
    yaw: 2.962
    on: table
    mass: 0.2
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.019
    height: 0.07
    position: [0.4935, -0.4355, 0.135]
    yaw: -1.75
    on: table
    mass: 0.155
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj11
    shape: box
    size: [0.037, 0.026, 0.106]
    position: [0.429, -0.176, 0.153]
    yaw: -0.903
    on: table
    mass: 0.14
    color: [0.2, 0.7, 0.75, 1]
  - name: obj12
    shape: cylinder
    radius: 0.0145
    height: 0.07
    position: [0.284, -0.324, 0.135]
    yaw: 0.908
    on: table
    mass: 0.165
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj13
    shape: box
    size: [0.039, 0.042, 0.077]
    position: [0.343, 0.338, 0.1385]
    yaw: 0.015
    on: table
    mass: 0.17
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj14
    shape: cylinder
    radius: 0.0145
    height: 0.104
    position: [0.4875, -0.112, 0.152]
    yaw: -2.324
    on: table
    mass: 0.13
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj15
    shape: box
    size: [0.042, 0.029, 0.105]
    position: [0.4875, 0.233, 0.1525]
    yaw: -1.761
    on: table
    mass: 0.09
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
goal:
  - (holding ?arm red)
