name: clutter_25_s8
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 8."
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
    radius: 0.021
    height: 0.106
    position: [0.399, -0.017, 0.153]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.035, 0.031, 0.117]
    position: [0.4695, -0.008, 0.1585]
    yaw: 0.125
    on: table
    mass: 0.17
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj02
    shape: cylinder
    radius: 0.0155
    height: 0.09
    position: [0.436, 0.0435, 0.145]
    yaw: 1.023
    on: table
    mass: 0.11
    color: [0.95, 0.8, 0.15, 1]
  - name: obj03
    shape: cylinder
    radius: 0.0145
    height: 0.086
    position: [0.377, 0.0435, 0.143]
    yaw: 1.92
    on: table
    mass: 0.16
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj04
    shape: cylinder
    radius: 0.015
    height: 0.101
    position: [0.3315, 0.0055, 0.1505]
    yaw: 2.818
    on: table
    mass: 0.065
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj05
    shape: box
    size: [0.036, 0.028, 0.112]
    position: [0.337, -0.057, 0.156]
    yaw: -2.567185307
    on: table
    mass: 0.175
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj06
    shape: cylinder
    radius: 0.016
    height: 0.096
    position: [0.392, -0.0885, 0.148]
    yaw: -1.670185307
    on: table
    mass: 0.095
    color: [0.6, 0.6, 0.6, 1]
  - name: obj07
    shape: box
    size: [0.027, 0.027, 0.09]
    position: [0.446, -0.0625, 0.145]
    yaw: -0.7721853072
    on: table
    mass: 0.1
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj08
    shape: box
    size: [0.028, 0.035, 0.076]
    position: [0.4735, 0.4255, 0.138]
    yaw: 0.268
    on: table
    mass: 0.06
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj09
    shape: box
    size: [0.039, 0.026, 0.067]
    position: [0.4515, -0.455, 0.1335]
    yaw: -0.317
    on: table
    mass: 0.115
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj10
    shape: cylinder
    radius: 0.017
    height: 0.074
    position: [0.43, 0.4155, 0.137]
    yaw: 2.973
    on: table
    mass: 0.055
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj11
    shape: cylinder
    radius: 0.018
    height: 0.076
    position: [0.515, -0.4435, 0.138]
    yaw: 0.069
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj12
    shape: box
    size: [0.04, 0.041, 0.102]
    position: [0.36, -0.2285, 0.151]
    yaw: 0.102
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj13
    shape: cylinder
    radius: 0.014
    height: 0.088
    position: [0.4545, 0.117, 0.144]
    yaw: 2.68
    on: table
    mass: 0.105
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj14
    shape: box
    size: [0.041, 0.028, 0.069]
    position: [0.3815, -0.3255, 0.1345]
    yaw: 0.446
    on: table
    mass: 0.09
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj15
    shape: box
    size: [0.042, 0.033, 0.066]
    position: [0.3635, 0.2955, 0.133]
    yaw: 2.496
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj16
    shape: box
    size: [0.034, 0.04, 0.12]
    position: [0.486, -0.2975, 0.16]
    yaw: 0.165
    on: table
    mass: 0.12
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj17
    shape: cylinder
    radius: 0.0165
    height: 0.096
    position: [0.451, -0.14, 0.148]
    yaw: 1.681
    on: table
    mass: 0.16
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj18
    shape: box
    size: [0.039, 0.034, 0.099]
    position: [0.4115, -0.1765, 0.1495]
    yaw: -1.964
    on: table
    mass: 0.065
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj19
    shape: cylinder
    radius: 0.019
    height: 0.113
    position: [0.4625, 0.236, 0.1565]
    yaw: 0.603
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj20
    shape: box
    size: [0.03, 0.036, 0.101]
    position: [0.263, -0.341, 0.1505]
    yaw: 3.093
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
  - name: obj21
    shape: cylinder
    radius: 0.02
    height: 0.085
    position: [0.2895, -0.2545, 0.1425]
    yaw: -1.255
    on: table
    mass: 0.165
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj22
    shape: box
    size: [0.037, 0.032, 0.067]
    position: [0.41, 0.1945, 0.1335]
    yaw: 2.884
    on: table
    mass: 0.085
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj23
    shape: box
    size: [0.036, 0.036, 0.063]
    position: [0.4535, 0.2945, 0.1315]
    yaw: 0.936
    on: table
    mass: 0.055
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj24
    shape: box
    size: [0.039, 0.034, 0.08]
    position: [0.255, -0.211, 0.14]
    yaw: 1.199
    on: table
    mass: 0.165
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj25
    shape: box
    size: [0.032, 0.031, 0.089]
    position: [0.437, -0.2345, 0.1445]
    yaw: 0.315
    on: table
    mass: 0.09
    color: [0.9, 0.55, 0.2, 1]
goal:
  - (holding ?arm red)
