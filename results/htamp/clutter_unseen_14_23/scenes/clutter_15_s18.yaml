name: clutter_15_s18
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 15 objects, side grasps only; seed 18."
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
    height: 0.104
    position: [0.383, -0.024, 0.152]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.035, 0.029, 0.113]
    position: [0.4495, -0.006, 0.1565]
    yaw: 0.265
    on: table
    mass: 0.06
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj02
    shape: box
    size: [0.035, 0.03, 0.089]
    position: [0.4, 0.0395, 0.1445]
    yaw: 1.312
    on: table
    mass: 0.19
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj03
    shape: box
    size: [0.036, 0.03, 0.102]
    position: [0.3355, 0.023, 0.151]
    yaw: 2.359
    on: table
    mass: 0.195
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj04
    shape: cylinder
    radius: 0.0185
    height: 0.116
    position: [0.3205, -0.041, 0.158]
    yaw: -2.876185307
    on: table
    mass: 0.1
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj05
    shape: cylinder
    radius: 0.02
    height: 0.113
    position: [0.3655, -0.0895, 0.1565]
    yaw: -1.829185307
    on: table
    mass: 0.155
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj06
    shape: box
    size: [0.031, 0.036, 0.108]
    position: [0.428, -0.069, 0.154]
    yaw: -0.7821853072
    on: table
    mass: 0.16
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj07
    shape: cylinder
    radius: 0.017
    height: 0.065
    position: [0.4945, 0.446, 0.1325]
    yaw: -2.11
    on: table
    mass: 0.135
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj08
    shape: box
    size: [0.041, 0.038, 0.062]
    position: [0.4725, -0.43, 0.131]
    yaw: 1.637
    on: table
    mass: 0.065
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj09
    shape: cylinder
    radius: 0.0185
    height: 0.063
    position: [0.4475, 0.445, 0.1315]
    yaw: -1.351
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj10
    shape: box
    size: [0.034, 0.032, 0.063]
    position: [0.4225, -0.431, 0.1315]
    yaw: -3.07
    on: table
    mass: 0.12
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj11
    shape: box
    size: [0.039, 0.041, 0.113]
    position: [0.358, 0.1985, 0.1565]
    yaw: 2.127
    on: table
    mass: 0.08
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj12
    shape: box
    size: [0.034, 0.033, 0.113]
    position: [0.4915, 0.2835, 0.1565]
    yaw: -0.857
    on: table
    mass: 0.165
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj13
    shape: box
    size: [0.041, 0.028, 0.073]
    position: [0.4685, -0.107, 0.1365]
    yaw: -0.579
    on: table
    mass: 0.195
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj14
    shape: box
    size: [0.041, 0.026, 0.111]
    position: [0.4535, 0.2145, 0.1555]
    yaw: 2.328
    on: table
    mass: 0.145
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj15
    shape: box
    size: [0.04, 0.034, 0.119]
    position: [0.264, 0.2995, 0.1595]
    yaw: -0.683
    on: table
    mass: 0.16
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
