name: clutter_25_s8_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 8, variant 1."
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
    height: 0.105
    position: [0.41, -0.02, 0.1525]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.016
    height: 0.098
    position: [0.464, 0.0165, 0.149]
    yaw: 0.595
    on: table
    mass: 0.125
    color: [0.15, 0.65, 0.3, 1]
  - name: obj02
    shape: box
    size: [0.034, 0.032, 0.097]
    position: [0.4155, 0.0505, 0.1485]
    yaw: 1.492
    on: table
    mass: 0.09
    color: [0.2, 0.45, 0.85, 1]
  - name: obj03
    shape: box
    size: [0.029, 0.025, 0.086]
    position: [0.3595, 0.0275, 0.143]
    yaw: 2.39
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj04
    shape: cylinder
    radius: 0.016
    height: 0.105
    position: [0.3395, -0.0305, 0.1525]
    yaw: -2.996185307
    on: table
    mass: 0.17
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj05
    shape: box
    size: [0.031, 0.027, 0.099]
    position: [0.376, -0.0785, 0.1495]
    yaw: -2.098185307
    on: table
    mass: 0.09
    color: [0.95, 0.8, 0.15, 1]
  - name: obj06
    shape: cylinder
    radius: 0.018
    height: 0.101
    position: [0.436, -0.087, 0.1505]
    yaw: -1.200185307
    on: table
    mass: 0.155
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj07
    shape: cylinder
    radius: 0.015
    height: 0.111
    position: [0.4775, -0.041, 0.1555]
    yaw: -0.3031853072
    on: table
    mass: 0.175
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj08
    shape: cylinder
    radius: 0.02
    height: 0.06
    position: [0.49, 0.424, 0.13]
    yaw: -0.454
    on: table
    mass: 0.15
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj09
    shape: cylinder
    radius: 0.02
    height: 0.078
    position: [0.43, -0.4435, 0.139]
    yaw: -1.843
    on: table
    mass: 0.135
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj10
    shape: box
    size: [0.025, 0.031, 0.073]
    position: [0.4325, 0.439, 0.1365]
    yaw: 2.689
    on: table
    mass: 0.09
    color: [0.15, 0.65, 0.3, 1]
  - name: obj11
    shape: box
    size: [0.029, 0.039, 0.064]
    position: [0.498, -0.4585, 0.132]
    yaw: 1.485
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj12
    shape: cylinder
    radius: 0.0165
    height: 0.098
    position: [0.3385, 0.2555, 0.149]
    yaw: 0.008
    on: table
    mass: 0.095
    color: [0.15, 0.65, 0.3, 1]
  - name: obj13
    shape: box
    size: [0.039, 0.033, 0.119]
    position: [0.389, 0.239, 0.1595]
    yaw: 2.373
    on: table
    mass: 0.095
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj14
    shape: box
    size: [0.025, 0.025, 0.09]
    position: [0.4955, 0.092, 0.145]
    yaw: 0.272
    on: table
    mass: 0.16
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj15
    shape: cylinder
    radius: 0.0135
    height: 0.103
    position: [0.4815, -0.319, 0.1515]
    yaw: -2.851
    on: table
    mass: 0.115
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj16
    shape: box
    size: [0.039, 0.032, 0.082]
    position: [0.408, -0.197, 0.141]
    yaw: 0.925
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj17
    shape: box
    size: [0.033, 0.028, 0.103]
    position: [0.395, 0.287, 0.1515]
    yaw: 2.794
    on: table
    mass: 0.06
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj18
    shape: cylinder
    radius: 0.02
    height: 0.111
    position: [0.3665, 0.33, 0.1555]
    yaw: -3.071
    on: table
    mass: 0.075
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj19
    shape: box
    size: [0.033, 0.041, 0.07]
    position: [0.478, -0.153, 0.135]
    yaw: 3.01
    on: table
    mass: 0.11
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj20
    shape: box
    size: [0.025, 0.035, 0.119]
    position: [0.447, 0.144, 0.1595]
    yaw: -0.18
    on: table
    mass: 0.2
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj21
    shape: box
    size: [0.041, 0.041, 0.105]
    position: [0.429, -0.3245, 0.1525]
    yaw: 2.453
    on: table
    mass: 0.1
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj22
    shape: cylinder
    radius: 0.016
    height: 0.087
    position: [0.4135, 0.1, 0.1435]
    yaw: -0.458
    on: table
    mass: 0.15
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj23
    shape: box
    size: [0.032, 0.036, 0.066]
    position: [0.38, -0.258, 0.133]
    yaw: 1.43
    on: table
    mass: 0.195
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj24
    shape: box
    size: [0.039, 0.028, 0.074]
    position: [0.4495, 0.215, 0.137]
    yaw: 2.68
    on: table
    mass: 0.05
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj25
    shape: box
    size: [0.031, 0.032, 0.088]
    position: [0.4705, 0.284, 0.144]
    yaw: 2.678
    on: table
    mass: 0.075
    color: [0.6, 0.6, 0.6, 1]
    features: [light]
goal:
  - (holding ?arm red)
