name: clutter_25_s2_v5
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 2, variant 5."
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
    height: 0.099
    position: [0.381, 0.02, 0.1495]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0125
    height: 0.095
    position: [0.451, 0.033, 0.1475]
    yaw: 0.182
    on: table
    mass: 0.13
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj02
    shape: cylinder
    radius: 0.014
    height: 0.103
    position: [0.4155, 0.0845, 0.1515]
    yaw: 1.08
    on: table
    mass: 0.09
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj03
    shape: cylinder
    radius: 0.0125
    height: 0.093
    position: [0.3555, 0.079, 0.1465]
    yaw: 1.977
    on: table
    mass: 0.195
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj04
    shape: cylinder
    radius: 0.016
    height: 0.094
    position: [0.315, 0.038, 0.147]
    yaw: 2.875
    on: table
    mass: 0.195
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj05
    shape: box
    size: [0.033, 0.033, 0.108]
    position: [0.32, -0.0245, 0.154]
    yaw: -2.511185307
    on: table
    mass: 0.115
    color: [0.55, 0.35, 0.75, 1]
  - name: obj06
    shape: box
    size: [0.032, 0.035, 0.089]
    position: [0.378, -0.05, 0.1445]
    yaw: -1.613185307
    on: table
    mass: 0.12
    color: [0.95, 0.8, 0.15, 1]
  - name: obj07
    shape: cylinder
    radius: 0.015
    height: 0.116
    position: [0.433, -0.0255, 0.158]
    yaw: -0.7151853072
    on: table
    mass: 0.12
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj08
    shape: cylinder
    radius: 0.013
    height: 0.071
    position: [0.4495, 0.431, 0.1355]
    yaw: 3.079
    on: table
    mass: 0.105
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj09
    shape: box
    size: [0.033, 0.029, 0.08]
    position: [0.512, -0.442, 0.14]
    yaw: 2.524
    on: table
    mass: 0.105
    color: [0.95, 0.8, 0.15, 1]
  - name: obj10
    shape: box
    size: [0.038, 0.035, 0.076]
    position: [0.511, 0.4435, 0.138]
    yaw: 2.894
    on: table
    mass: 0.13
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj11
    shape: box
    size: [0.031, 0.034, 0.075]
    position: [0.4435, -0.446, 0.1375]
    yaw: 3.002
    on: table
    mass: 0.06
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj12
    shape: box
    size: [0.032, 0.032, 0.093]
    position: [0.4935, 0.1575, 0.1465]
    yaw: -0.054
    on: table
    mass: 0.055
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj13
    shape: box
    size: [0.03, 0.04, 0.079]
    position: [0.4575, -0.0895, 0.1395]
    yaw: -2.514
    on: table
    mass: 0.15
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj14
    shape: box
    size: [0.039, 0.035, 0.1]
    position: [0.347, -0.1605, 0.15]
    yaw: 2.853
    on: table
    mass: 0.175
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj15
    shape: box
    size: [0.03, 0.036, 0.07]
    position: [0.2825, -0.303, 0.135]
    yaw: -1.722
    on: table
    mass: 0.1
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj16
    shape: cylinder
    radius: 0.015
    height: 0.077
    position: [0.5, -0.1335, 0.1385]
    yaw: 1.468
    on: table
    mass: 0.185
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj17
    shape: box
    size: [0.034, 0.032, 0.085]
    position: [0.2985, 0.317, 0.1425]
    yaw: 0.449
    on: table
    mass: 0.11
    color: [0.2, 0.7, 0.75, 1]
  - name: obj18
    shape: box
    size: [0.025, 0.038, 0.116]
    position: [0.311, -0.2025, 0.158]
    yaw: 0.216
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj19
    shape: cylinder
    radius: 0.02
    height: 0.096
    position: [0.288, -0.1435, 0.148]
    yaw: 1.757
    on: table
    mass: 0.11
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj20
    shape: box
    size: [0.038, 0.042, 0.076]
    position: [0.374, 0.2625, 0.138]
    yaw: 3.111
    on: table
    mass: 0.09
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj21
    shape: box
    size: [0.035, 0.035, 0.064]
    position: [0.4605, -0.23, 0.132]
    yaw: 0.398
    on: table
    mass: 0.18
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj22
    shape: box
    size: [0.037, 0.037, 0.114]
    position: [0.2675, -0.234, 0.157]
    yaw: 2.175
    on: table
    mass: 0.14
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj23
    shape: box
    size: [0.03, 0.035, 0.077]
    position: [0.421, 0.1695, 0.1385]
    yaw: 1.153
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj24
    shape: cylinder
    radius: 0.02
    height: 0.076
    position: [0.377, -0.328, 0.138]
    yaw: -0.09
    on: table
    mass: 0.065
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj25
    shape: box
    size: [0.036, 0.031, 0.1]
    position: [0.4965, -0.0545, 0.15]
    yaw: -2.976
    on: table
    mass: 0.115
    color: [0.95, 0.8, 0.15, 1]
goal:
  - (holding ?arm red)
