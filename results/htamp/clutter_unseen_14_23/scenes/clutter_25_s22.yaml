name: clutter_25_s22
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 22."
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
    position: [0.41, 0.025, 0.1525]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.013
    height: 0.117
    position: [0.4765, 0.036, 0.1585]
    yaw: 0.166
    on: table
    mass: 0.09
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj02
    shape: cylinder
    radius: 0.015
    height: 0.113
    position: [0.4415, 0.0815, 0.1565]
    yaw: 1.063
    on: table
    mass: 0.165
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj03
    shape: cylinder
    radius: 0.016
    height: 0.098
    position: [0.385, 0.0855, 0.149]
    yaw: 1.961
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
  - name: obj04
    shape: box
    size: [0.026, 0.029, 0.118]
    position: [0.3435, 0.0445, 0.159]
    yaw: 2.858
    on: table
    mass: 0.17
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj05
    shape: box
    size: [0.029, 0.032, 0.091]
    position: [0.3575, -0.012, 0.1455]
    yaw: -2.527185307
    on: table
    mass: 0.175
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj06
    shape: cylinder
    radius: 0.013
    height: 0.119
    position: [0.406, -0.0415, 0.1595]
    yaw: -1.629185307
    on: table
    mass: 0.19
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj07
    shape: box
    size: [0.03, 0.03, 0.094]
    position: [0.46, -0.02, 0.147]
    yaw: -0.7321853072
    on: table
    mass: 0.1
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj08
    shape: box
    size: [0.032, 0.038, 0.062]
    position: [0.488, 0.447, 0.131]
    yaw: 0.654
    on: table
    mass: 0.075
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj09
    shape: cylinder
    radius: 0.0135
    height: 0.061
    position: [0.5005, -0.4375, 0.1305]
    yaw: 0.664
    on: table
    mass: 0.16
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.0205
    height: 0.073
    position: [0.44, 0.4325, 0.1365]
    yaw: 0.379
    on: table
    mass: 0.09
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj11
    shape: cylinder
    radius: 0.013
    height: 0.062
    position: [0.4545, -0.4245, 0.131]
    yaw: 1.73
    on: table
    mass: 0.065
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj12
    shape: box
    size: [0.038, 0.04, 0.1]
    position: [0.4435, -0.143, 0.15]
    yaw: 1.703
    on: table
    mass: 0.175
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj13
    shape: cylinder
    radius: 0.018
    height: 0.115
    position: [0.464, 0.1245, 0.1575]
    yaw: 2.398
    on: table
    mass: 0.065
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj14
    shape: cylinder
    radius: 0.0195
    height: 0.101
    position: [0.341, -0.211, 0.1505]
    yaw: -1.44
    on: table
    mass: 0.085
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj15
    shape: cylinder
    radius: 0.0135
    height: 0.109
    position: [0.406, -0.2645, 0.1545]
    yaw: -0.227
    on: table
    mass: 0.13
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj16
    shape: cylinder
    radius: 0.02
    height: 0.094
    position: [0.451, 0.199, 0.147]
    yaw: -1.303
    on: table
    mass: 0.07
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj17
    shape: cylinder
    radius: 0.013
    height: 0.095
    position: [0.2745, -0.2345, 0.1475]
    yaw: -2.311
    on: table
    mass: 0.18
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj18
    shape: cylinder
    radius: 0.018
    height: 0.102
    position: [0.4735, -0.079, 0.151]
    yaw: -0.725
    on: table
    mass: 0.055
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj19
    shape: box
    size: [0.031, 0.033, 0.083]
    position: [0.3205, -0.2815, 0.1415]
    yaw: -1.103
    on: table
    mass: 0.17
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj20
    shape: cylinder
    radius: 0.0145
    height: 0.096
    position: [0.403, 0.2655, 0.148]
    yaw: -1.809
    on: table
    mass: 0.17
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj21
    shape: box
    size: [0.038, 0.039, 0.083]
    position: [0.432, 0.31, 0.1415]
    yaw: -2.678
    on: table
    mass: 0.19
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj22
    shape: cylinder
    radius: 0.0165
    height: 0.109
    position: [0.484, 0.078, 0.1545]
    yaw: 0.676
    on: table
    mass: 0.17
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj23
    shape: box
    size: [0.027, 0.029, 0.077]
    position: [0.4015, -0.099, 0.1385]
    yaw: 1.391
    on: table
    mass: 0.135
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj24
    shape: box
    size: [0.04, 0.027, 0.073]
    position: [0.2775, -0.3365, 0.1365]
    yaw: 1.239
    on: table
    mass: 0.065
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj25
    shape: cylinder
    radius: 0.0155
    height: 0.098
    position: [0.5015, -0.3315, 0.149]
    yaw: 2.354
    on: table
    mass: 0.185
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
goal:
  - (holding ?arm red)
