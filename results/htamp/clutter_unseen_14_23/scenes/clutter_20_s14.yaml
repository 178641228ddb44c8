name: clutter_20_s14
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 14."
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
    height: 0.106
    position: [0.407, -0.014, 0.153]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0135
    height: 0.12
    position: [0.4655, 0.0175, 0.16]
    yaw: 0.493
    on: table
    mass: 0.095
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj02
    shape: cylinder
    radius: 0.0175
    height: 0.104
    position: [0.409, 0.0525, 0.152]
    yaw: 1.54
    on: table
    mass: 0.16
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj03
    shape: cylinder
    radius: 0.019
    height: 0.096
    position: [0.347, 0.023, 0.148]
    yaw: 2.588
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj04
    shape: cylinder
    radius: 0.0155
    height: 0.107
    position: [0.349, -0.045, 0.1535]
    yaw: -2.648185307
    on: table
    mass: 0.105
    color: [0.2, 0.45, 0.85, 1]
  - name: obj05
    shape: box
    size: [0.027, 0.037, 0.098]
    position: [0.405, -0.0785, 0.149]
    yaw: -1.601185307
    on: table
    mass: 0.05
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj06
    shape: box
    size: [0.037, 0.032, 0.099]
    position: [0.467, -0.051, 0.1495]
    yaw: -0.5541853072
    on: table
    mass: 0.14
    color: [0.15, 0.65, 0.3, 1]
  - name: obj07
    shape: box
    size: [0.028, 0.031, 0.077]
    position: [0.426, 0.4375, 0.1385]
    yaw: -1.575
    on: table
    mass: 0.195
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj08
    shape: cylinder
    radius: 0.013
    height: 0.062
    position: [0.435, -0.422, 0.131]
    yaw: -0.237
    on: table
    mass: 0.07
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj09
    shape: cylinder
    radius: 0.0185
    height: 0.071
    position: [0.486, 0.4265, 0.1355]
    yaw: 2.224
    on: table
    mass: 0.155
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj10
    shape: cylinder
    radius: 0.0135
    height: 0.077
    position: [0.515, -0.4335, 0.1385]
    yaw: 1.704
    on: table
    mass: 0.12
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj11
    shape: cylinder
    radius: 0.0205
    height: 0.111
    position: [0.391, 0.1375, 0.1555]
    yaw: -1.939
    on: table
    mass: 0.105
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj12
    shape: box
    size: [0.03, 0.038, 0.072]
    position: [0.4735, 0.116, 0.136]
    yaw: 0.01
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj13
    shape: box
    size: [0.028, 0.035, 0.112]
    position: [0.3315, 0.1635, 0.156]
    yaw: -0.348
    on: table
    mass: 0.15
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj14
    shape: cylinder
    radius: 0.0185
    height: 0.119
    position: [0.239, -0.2845, 0.1595]
    yaw: 0.077
    on: table
    mass: 0.175
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj15
    shape: cylinder
    radius: 0.0175
    height: 0.095
    position: [0.309, 0.2365, 0.1475]
    yaw: -2.741
    on: table
    mass: 0.085
    color: [0.9, 0.55, 0.2, 1]
  - name: obj16
    shape: cylinder
    radius: 0.013
    height: 0.091
    position: [0.463, -0.1485, 0.1455]
    yaw: -0.566
    on: table
    mass: 0.085
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj17
    shape: cylinder
    radius: 0.0145
    height: 0.105
    position: [0.2905, -0.176, 0.1525]
    yaw: -1.596
    on: table
    mass: 0.115
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj18
    shape: cylinder
    radius: 0.0155
    height: 0.063
    position: [0.44, 0.308, 0.1315]
    yaw: -2.56
    on: table
    mass: 0.18
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj19
    shape: box
    size: [0.039, 0.034, 0.072]
    position: [0.484, 0.292, 0.136]
    yaw: 1.185
    on: table
    mass: 0.06
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj20
    shape: cylinder
    radius: 0.0205
    height: 0.099
    position: [0.26, -0.224, 0.1495]
    yaw: 1.076
    on: table
    mass: 0.085
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
goal:
  - (holding ?arm red)
