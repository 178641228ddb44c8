name: clutter_15_s3_v6
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 15 objects, side grasps only; seed 3, variant 6."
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
    height: 0.099
    position: [0.386, 0.017, 0.1495]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.014
    height: 0.088
    position: [0.4305, 0.0695, 0.144]
    yaw: 0.868
    on: table
    mass: 0.17
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj02
    shape: cylinder
    radius: 0.0125
    height: 0.107
    position: [0.3645, 0.0765, 0.1535]
    yaw: 1.915
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj03
    shape: cylinder
    radius: 0.018
    height: 0.106
    position: [0.318, 0.0295, 0.153]
    yaw: 2.962
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj04
    shape: box
    size: [0.027, 0.033, 0.11]
    position: [0.345, -0.031, 0.155]
    yaw: -2.274185307
    on: table
    mass: 0.05
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj05
    shape: box
    size: [0.036, 0.039, 0.112]
    position: [0.4095, -0.048, 0.156]
    yaw: -1.227185307
    on: table
    mass: 0.075
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj06
    shape: box
    size: [0.026, 0.033, 0.097]
    position: [0.452, 0.005, 0.1485]
    yaw: -0.1791853072
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
  - name: obj07
    shape: cylinder
    radius: 0.016
    height: 0.068
    position: [0.4305, 0.426, 0.134]
    yaw: -2.108
    on: table
    mass: 0.165
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj08
    shape: cylinder
    radius: 0.0185
    height: 0.07
    position: [0.5125, -0.4385, 0.135]
    yaw: -2.541
    on: table
    mass: 0.13
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj09
    shape: box
    size: [0.026, 0.038, 0.061]
    position: [0.4975, 0.437, 0.1305]
    yaw: 0.453
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj10
    shape: cylinder
    radius: 0.016
    height: 0.071
    position: [0.429, -0.441, 0.1355]
    yaw: 1.569
    on: table
    mass: 0.155
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj11
    shape: cylinder
    radius: 0.0155
    height: 0.074
    position: [0.458, -0.151, 0.137]
    yaw: -2.147
    on: table
    mass: 0.06
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj12
    shape: box
    size: [0.028, 0.037, 0.113]
    position: [0.41, 0.3105, 0.1565]
    yaw: -3.094
    on: table
    mass: 0.175
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj13
    shape: box
    size: [0.035, 0.028, 0.116]
    position: [0.3835, -0.259, 0.158]
    yaw: -1.291
    on: table
    mass: 0.085
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj14
    shape: cylinder
    radius: 0.0175
    height: 0.065
    position: [0.5015, -0.2615, 0.1325]
    yaw: -1.297
    on: table
    mass: 0.06
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj15
    shape: cylinder
    radius: 0.0205
    height: 0.116
    position: [0.451, 0.1555, 0.158]
    yaw: -0.751
    on: table
    mass: 0.165
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
