name: clutter_20_s1_v3
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 1, variant 3."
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
    height: 0.105
    position: [0.407, 0.026, 0.1525]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.035, 0.029, 0.111]
    position: [0.4675, 0.0555, 0.1555]
    yaw: 0.457
    on: table
    mass: 0.105
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj02
    shape: box
    size: [0.026, 0.031, 0.085]
    position: [0.411, 0.0835, 0.1425]
    yaw: 1.504
    on: table
    mass: 0.12
    color: [0.15, 0.65, 0.3, 1]
  - name: obj03
    shape: box
    size: [0.03, 0.033, 0.107]
    position: [0.3545, 0.061, 0.1535]
    yaw: 2.551
    on: table
    mass: 0.14
    color: [0.45, 0.3, 0.2, 1]
  - name: obj04
    shape: cylinder
    radius: 0.0145
    height: 0.113
    position: [0.354, 0, 0.1565]
    yaw: -2.685185307
    on: table
    mass: 0.2
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj05
    shape: box
    size: [0.038, 0.026, 0.087]
    position: [0.4025, -0.038, 0.1435]
    yaw: -1.637185307
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj06
    shape: cylinder
    radius: 0.013
    height: 0.119
    position: [0.4575, -0.008, 0.1595]
    yaw: -0.5901853072
    on: table
    mass: 0.055
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj07
    shape: cylinder
    radius: 0.014
    height: 0.074
    position: [0.4775, 0.43, 0.137]
    yaw: -2.812
    on: table
    mass: 0.085
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj08
    shape: cylinder
    radius: 0.018
    height: 0.062
    position: [0.456, -0.432, 0.131]
    yaw: 0.304
    on: table
    mass: 0.08
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj09
    shape: box
    size: [0.028, 0.032, 0.075]
    position: [0.431, 0.432, 0.1375]
    yaw: 2.827
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj10
    shape: box
    size: [0.035, 0.031, 0.064]
    position: [0.507, -0.451, 0.132]
    yaw: -2.903
    on: table
    mass: 0.15
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj11
    shape: box
    size: [0.031, 0.025, 0.07]
    position: [0.2485, -0.147, 0.135]
    yaw: 2.89
    on: table
    mass: 0.06
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj12
    shape: box
    size: [0.035, 0.04, 0.119]
    position: [0.465, 0.116, 0.1595]
    yaw: -0.819
    on: table
    mass: 0.09
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj13
    shape: cylinder
    radius: 0.0125
    height: 0.082
    position: [0.459, -0.1335, 0.141]
    yaw: 1.6
    on: table
    mass: 0.055
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj14
    shape: box
    size: [0.03, 0.034, 0.063]
    position: [0.373, -0.1825, 0.1315]
    yaw: 3.07
    on: table
    mass: 0.16
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj15
    shape: cylinder
    radius: 0.02
    height: 0.116
    position: [0.4715, -0.2145, 0.158]
    yaw: -0.538
    on: table
    mass: 0.08
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj16
    shape: box
    size: [0.033, 0.037, 0.079]
    position: [0.3145, -0.1765, 0.1395]
    yaw: 2.613
    on: table
    mass: 0.125
    color: [0.15, 0.65, 0.3, 1]
  - name: obj17
    shape: cylinder
    radius: 0.0165
    height: 0.097
    position: [0.364, 0.173, 0.1485]
    yaw: -0.507
    on: table
    mass: 0.175
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj18
    shape: cylinder
    radius: 0.0195
    height: 0.099
    position: [0.4915, 0.168, 0.1495]
    yaw: -0.585
    on: table
    mass: 0.14
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj19
    shape: box
    size: [0.037, 0.034, 0.071]
    position: [0.4125, -0.2915, 0.1355]
    yaw: -1.427
    on: table
    mass: 0.175
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj20
    shape: cylinder
    radius: 0.0165
    height: 0.092
    position: [0.351, -0.2965, 0.146]
    yaw: 0.7
    on: table
    mass: 0.175
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
goal:
  - (holding ?arm red)
