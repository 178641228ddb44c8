name: clutter_15_s14
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 15 objects, side grasps only; seed 14."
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
    height: 0.098
    position: [0.402, -0.03, 0.149]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0165
    height: 0.096
    position: [0.4665, 0, 0.148]
    yaw: 0.437
    on: table
    mass: 0.05
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj02
    shape: box
    size: [0.036, 0.027, 0.086]
    position: [0.408, 0.0385, 0.143]
    yaw: 1.484
    on: table
    mass: 0.17
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj03
    shape: cylinder
    radius: 0.017
    height: 0.095
    position: [0.3455, 0.0095, 0.1475]
    yaw: 2.531
    on: table
    mass: 0.065
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj04
    shape: box
    size: [0.029, 0.037, 0.088]
    position: [0.3415, -0.058, 0.144]
    yaw: -2.705185307
    on: table
    mass: 0.1
    color: [0.2, 0.45, 0.85, 1]
  - name: obj05
    shape: box
    size: [0.027, 0.033, 0.107]
    position: [0.3965, -0.093, 0.1535]
    yaw: -1.658185307
    on: table
    mass: 0.085
    color: [0.15, 0.65, 0.3, 1]
  - name: obj06
    shape: cylinder
    radius: 0.018
    height: 0.095
    position: [0.461, -0.0715, 0.1475]
    yaw: -0.6101853072
    on: table
    mass: 0.06
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj07
    shape: cylinder
    radius: 0.015
    height: 0.068
    position: [0.5075, 0.4155, 0.134]
    yaw: -1.729
    on: table
    mass: 0.085
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj08
    shape: cylinder
    radius: 0.015
    height: 0.077
    position: [0.514, -0.453, 0.1385]
    yaw: 0.096
    on: table
    mass: 0.125
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj09
    shape: box
    size: [0.035, 0.032, 0.068]
    position: [0.438, 0.449, 0.134]
    yaw: 2.669
    on: table
    mass: 0.115
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj10
    shape: cylinder
    radius: 0.018
    height: 0.067
    position: [0.449, -0.424, 0.1335]
    yaw: 1.137
    on: table
    mass: 0.165
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj11
    shape: cylinder
    radius: 0.016
    height: 0.1
    position: [0.3785, 0.331, 0.15]
    yaw: -2.42
    on: table
    mass: 0.1
    color: [0.2, 0.45, 0.85, 1]
  - name: obj12
    shape: cylinder
    radius: 0.0155
    height: 0.071
    position: [0.432, -0.2755, 0.1355]
    yaw: -2.69
    on: table
    mass: 0.1
    color: [0.45, 0.3, 0.2, 1]
  - name: obj13
    shape: cylinder
    radius: 0.0145
    height: 0.115
    position: [0.431, -0.206, 0.1575]
    yaw: -2.701
    on: table
    mass: 0.165
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj14
    shape: cylinder
    radius: 0.0125
    height: 0.067
    position: [0.324, 0.3405, 0.1335]
    yaw: -1.01
    on: table
    mass: 0.155
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj15
    shape: box
    size: [0.038, 0.027, 0.064]
    position: [0.466, 0.317, 0.132]
    yaw: 3.13
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
goal:
  - (holding ?arm red)
