name: clutter_20_s4_v2
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 4, variant 2."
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
    height: 0.103
    position: [0.419, -0.028, 0.1515]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.027, 0.037, 0.097]
    position: [0.483, -0.026, 0.1485]
    yaw: 0.032
    on: table
    mass: 0.11
    color: [0.45, 0.3, 0.2, 1]
  - name: obj02
    shape: box
    size: [0.026, 0.035, 0.116]
    position: [0.45, 0.0295, 0.158]
    yaw: 1.079
    on: table
    mass: 0.06
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj03
    shape: cylinder
    radius: 0.013
    height: 0.12
    position: [0.3855, 0.0255, 0.16]
    yaw: 2.126
    on: table
    mass: 0.09
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj04
    shape: cylinder
    radius: 0.015
    height: 0.119
    position: [0.3495, -0.03, 0.1595]
    yaw: -3.110185307
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj05
    shape: box
    size: [0.039, 0.027, 0.102]
    position: [0.387, -0.088, 0.151]
    yaw: -2.063185307
    on: table
    mass: 0.085
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj06
    shape: cylinder
    radius: 0.019
    height: 0.116
    position: [0.457, -0.0895, 0.158]
    yaw: -1.015185307
    on: table
    mass: 0.2
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj07
    shape: box
    size: [0.041, 0.03, 0.065]
    position: [0.4635, 0.437, 0.1325]
    yaw: -1.685
    on: table
    mass: 0.055
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj08
    shape: cylinder
    radius: 0.018
    height: 0.062
    position: [0.4935, -0.4275, 0.131]
    yaw: -1.493
    on: table
    mass: 0.2
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj09
    shape: cylinder
    radius: 0.0185
    height: 0.06
    position: [0.514, 0.4275, 0.13]
    yaw: -0.293
    on: table
    mass: 0.07
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj10
    shape: box
    size: [0.026, 0.042, 0.061]
    position: [0.4485, -0.421, 0.1305]
    yaw: -0.552
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj11
    shape: box
    size: [0.032, 0.04, 0.074]
    position: [0.4455, 0.3035, 0.137]
    yaw: -2.401
    on: table
    mass: 0.085
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj12
    shape: cylinder
    radius: 0.0195
    height: 0.114
    position: [0.27, 0.274, 0.157]
    yaw: -1.298
    on: table
    mass: 0.17
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj13
    shape: box
    size: [0.04, 0.036, 0.083]
    position: [0.44, 0.1645, 0.1415]
    yaw: -2.538
    on: table
    mass: 0.14
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj14
    shape: box
    size: [0.04, 0.032, 0.062]
    position: [0.449, -0.316, 0.131]
    yaw: 0.877
    on: table
    mass: 0.115
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj15
    shape: cylinder
    radius: 0.0135
    height: 0.112
    position: [0.2765, 0.061, 0.156]
    yaw: -1.761
    on: table
    mass: 0.125
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj16
    shape: cylinder
    radius: 0.0175
    height: 0.087
    position: [0.2525, -0.14, 0.1435]
    yaw: 0.251
    on: table
    mass: 0.165
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj17
    shape: box
    size: [0.032, 0.04, 0.107]
    position: [0.465, -0.14, 0.1535]
    yaw: -0.956
    on: table
    mass: 0.145
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj18
    shape: box
    size: [0.042, 0.034, 0.112]
    position: [0.4875, 0.1275, 0.156]
    yaw: 2.896
    on: table
    mass: 0.19
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj19
    shape: cylinder
    radius: 0.0185
    height: 0.079
    position: [0.3615, 0.207, 0.1395]
    yaw: -0.495
    on: table
    mass: 0.195
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj20
    shape: box
    size: [0.04, 0.028, 0.097]
    position: [0.3475, 0.316, 0.1485]
    yaw: -1.396
    on: table
    mass: 0.105
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
goal:
  - (holding ?arm red)
