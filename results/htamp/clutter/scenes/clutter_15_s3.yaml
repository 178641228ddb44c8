name: clutter_15_s3
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 15 objects, side grasps only; seed 3."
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
    height: 0.102
    position: [0.412, -0.026, 0.151]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0145
    height: 0.087
    position: [0.4625, 0.003, 0.1435]
    yaw: 0.517
    on: table
    mass: 0.175
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj02
    shape: box
    size: [0.04, 0.03, 0.114]
    position: [0.4125, 0.0375, 0.157]
    yaw: 1.565
    on: table
    mass: 0.065
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj03
    shape: cylinder
    radius: 0.0155
    height: 0.115
    position: [0.357, 0.006, 0.1575]
    yaw: 2.612
    on: table
    mass: 0.16
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj04
    shape: cylinder
    radius: 0.015
    height: 0.098
    position: [0.3605, -0.0555, 0.149]
    yaw: -2.624185307
    on: table
    mass: 0.18
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj05
    shape: box
    size: [0.036, 0.028, 0.101]
    position: [0.4115, -0.088, 0.1505]
    yaw: -1.577185307
    on: table
    mass: 0.055
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj06
    shape: box
    size: [0.025, 0.028, 0.087]
    position: [0.4625, -0.0555, 0.1435]
    yaw: -0.5301853072
    on: table
    mass: 0.14
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj07
    shape: box
    size: [0.042, 0.029, 0.068]
    position: [0.482, 0.4475, 0.134]
    yaw: 1.676
    on: table
    mass: 0.125
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj08
    shape: box
    size: [0.025, 0.029, 0.075]
    position: [0.459, -0.44, 0.1375]
    yaw: 0.646
    on: table
    mass: 0.145
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj09
    shape: box
    size: [0.033, 0.028, 0.078]
    position: [0.433, 0.4475, 0.139]
    yaw: -2.218
    on: table
    mass: 0.095
    color: [0.45, 0.3, 0.2, 1]
  - name: obj10
    shape: cylinder
    radius: 0.0145
    height: 0.068
    position: [0.5105, -0.4305, 0.134]
    yaw: 0.327
    on: table
    mass: 0.17
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj11
    shape: box
    size: [0.037, 0.033, 0.118]
    position: [0.362, -0.232, 0.159]
    yaw: 2.83
    on: table
    mass: 0.085
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj12
    shape: box
    size: [0.035, 0.035, 0.071]
    position: [0.2705, 0.3085, 0.1355]
    yaw: 1.924
    on: table
    mass: 0.155
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj13
    shape: cylinder
    radius: 0.014
    height: 0.061
    position: [0.2505, 0.2125, 0.1305]
    yaw: 0.938
    on: table
    mass: 0.06
    color: [0.9, 0.55, 0.2, 1]
    features: [small, light]
  - name: obj14
    shape: box
    size: [0.025, 0.04, 0.065]
    position: [0.451, 0.2985, 0.1325]
    yaw: 1.823
    on: table
    mass: 0.14
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj15
    shape: box
    size: [0.035, 0.031, 0.082]
    position: [0.3705, -0.2955, 0.141]
    yaw: 1.922
    on: table
    mass: 0.175
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
goal:
  - (holding ?arm red)
