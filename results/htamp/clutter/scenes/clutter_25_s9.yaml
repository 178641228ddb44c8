name: clutter_25_s9_v3
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 9, variant 3."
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
    height: 0.099
    position: [0.389, 0.025, 0.1495]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.033, 0.027, 0.103]
    position: [0.453, 0.056, 0.1515]
    yaw: 0.447
    on: table
    mass: 0.16
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj02
    shape: cylinder
    radius: 0.0175
    height: 0.105
    position: [0.405, 0.094, 0.1525]
    yaw: 1.345
    on: table
    mass: 0.175
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj03
    shape: box
    size: [0.033, 0.032, 0.106]
    position: [0.3455, 0.08, 0.153]
    yaw: 2.242
    on: table
    mass: 0.07
    color: [0.2, 0.45, 0.85, 1]
    features: [light]
  - name: obj04
    shape: box
    size: [0.034, 0.025, 0.113]
    position: [0.322, 0.025, 0.1565]
    yaw: 3.14
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj05
    shape: cylinder
    radius: 0.017
    height: 0.097
    position: [0.347, -0.0275, 0.1485]
    yaw: -2.246185307
    on: table
    mass: 0.185
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj06
    shape: cylinder
    radius: 0.017
    height: 0.116
    position: [0.4045, -0.043, 0.158]
    yaw: -1.348185307
    on: table
    mass: 0.16
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj07
    shape: box
    size: [0.034, 0.031, 0.106]
    position: [0.4535, -0.006, 0.153]
    yaw: -0.4501853072
    on: table
    mass: 0.105
    color: [0.55, 0.35, 0.75, 1]
  - name: obj08
    shape: box
    size: [0.028, 0.028, 0.063]
    position: [0.516, 0.4345, 0.1315]
    yaw: 1.137
    on: table
    mass: 0.105
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj09
    shape: cylinder
    radius: 0.02
    height: 0.069
    position: [0.502, -0.422, 0.1345]
    yaw: 0.918
    on: table
    mass: 0.16
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.0165
    height: 0.067
    position: [0.4205, 0.455, 0.1335]
    yaw: 2.831
    on: table
    mass: 0.125
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj11
    shape: cylinder
    radius: 0.016
    height: 0.071
    position: [0.4365, -0.433, 0.1355]
    yaw: 1.886
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj12
    shape: box
    size: [0.039, 0.034, 0.065]
    position: [0.3015, 0.2945, 0.1325]
    yaw: 0.827
    on: table
    mass: 0.145
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj13
    shape: cylinder
    radius: 0.0175
    height: 0.118
    position: [0.465, 0.3255, 0.159]
    yaw: -3.028
    on: table
    mass: 0.15
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj14
    shape: cylinder
    radius: 0.017
    height: 0.061
    position: [0.433, -0.2725, 0.1305]
    yaw: 0.272
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj15
    shape: cylinder
    radius: 0.013
    height: 0.085
    position: [0.4165, -0.177, 0.1425]
    yaw: -0.998
    on: table
    mass: 0.15
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj16
    shape: cylinder
    radius: 0.0135
    height: 0.081
    position: [0.383, -0.271, 0.1405]
    yaw: -3.075
    on: table
    mass: 0.075
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj17
    shape: cylinder
    radius: 0.015
    height: 0.092
    position: [0.257, -0.3135, 0.146]
    yaw: 2.294
    on: table
    mass: 0.16
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj18
    shape: box
    size: [0.026, 0.031, 0.075]
    position: [0.451, 0.2215, 0.1375]
    yaw: 2.714
    on: table
    mass: 0.14
    color: [0.45, 0.3, 0.2, 1]
  - name: obj19
    shape: box
    size: [0.034, 0.04, 0.1]
    position: [0.3675, 0.245, 0.15]
    yaw: -0.148
    on: table
    mass: 0.175
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj20
    shape: cylinder
    radius: 0.017
    height: 0.119
    position: [0.497, -0.1855, 0.1595]
    yaw: -2.381
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj21
    shape: cylinder
    radius: 0.0155
    height: 0.117
    position: [0.312, -0.316, 0.1585]
    yaw: 0.074
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj22
    shape: cylinder
    radius: 0.0175
    height: 0.092
    position: [0.436, 0.1365, 0.146]
    yaw: 0.2
    on: table
    mass: 0.145
    color: [0.6, 0.6, 0.6, 1]
  - name: obj23
    shape: box
    size: [0.039, 0.032, 0.085]
    position: [0.4315, -0.109, 0.1425]
    yaw: 1.62
    on: table
    mass: 0.17
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj24
    shape: cylinder
    radius: 0.013
    height: 0.113
    position: [0.3845, -0.143, 0.1565]
    yaw: -2.426
    on: table
    mass: 0.18
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj25
    shape: box
    size: [0.03, 0.041, 0.077]
    position: [0.2675, -0.257, 0.1385]
    yaw: 1.556
    on: table
    mass: 0.08
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
goal:
  - (holding ?arm red)
