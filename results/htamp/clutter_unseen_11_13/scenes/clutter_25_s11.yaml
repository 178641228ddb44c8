name: clutter_25_s11_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 11, variant 1."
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
    height: 0.109
    position: [0.398, -0.027, 0.1545]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.014
    height: 0.101
    position: [0.451, 0.011, 0.1505]
    yaw: 0.623
    on: table
    mass: 0.125
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj02
    shape: cylinder
    radius: 0.016
    height: 0.102
    position: [0.4015, 0.0395, 0.151]
    yaw: 1.521
    on: table
    mass: 0.095
    color: [0.9, 0.55, 0.2, 1]
  - name: obj03
    shape: box
    size: [0.029, 0.029, 0.112]
    position: [0.3455, 0.0195, 0.156]
    yaw: 2.418
    on: table
    mass: 0.16
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj04
    shape: cylinder
    radius: 0.016
    height: 0.116
    position: [0.3265, -0.0395, 0.158]
    yaw: -2.967185307
    on: table
    mass: 0.14
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj05
    shape: box
    size: [0.035, 0.026, 0.095]
    position: [0.3655, -0.087, 0.1475]
    yaw: -2.070185307
    on: table
    mass: 0.175
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj06
    shape: box
    size: [0.03, 0.028, 0.086]
    position: [0.425, -0.0905, 0.143]
    yaw: -1.172185307
    on: table
    mass: 0.065
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj07
    shape: box
    size: [0.029, 0.033, 0.12]
    position: [0.4645, -0.046, 0.16]
    yaw: -0.2741853072
    on: table
    mass: 0.155
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj08
    shape: cylinder
    radius: 0.0145
    height: 0.073
    position: [0.4675, 0.4125, 0.1365]
    yaw: 0.515
    on: table
    mass: 0.075
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj09
    shape: cylinder
    radius: 0.0135
    height: 0.073
    position: [0.5105, -0.4355, 0.1365]
    yaw: -0.703
    on: table
    mass: 0.185
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.0155
    height: 0.065
    position: [0.457, 0.4515, 0.1325]
    yaw: -1.283
    on: table
    mass: 0.065
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj11
    shape: box
    size: [0.028, 0.029, 0.064]
    position: [0.4495, -0.426, 0.132]
    yaw: 2.471
    on: table
    mass: 0.175
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj12
    shape: box
    size: [0.041, 0.029, 0.113]
    position: [0.4085, 0.1325, 0.1565]
    yaw: 0.939
    on: table
    mass: 0.135
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj13
    shape: box
    size: [0.03, 0.03, 0.077]
    position: [0.461, 0.065, 0.1385]
    yaw: 1.485
    on: table
    mass: 0.17
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj14
    shape: cylinder
    radius: 0.0135
    height: 0.093
    position: [0.4185, -0.3395, 0.1465]
    yaw: -1.133
    on: table
    mass: 0.185
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj15
    shape: box
    size: [0.04, 0.034, 0.107]
    position: [0.437, 0.182, 0.1535]
    yaw: 3.094
    on: table
    mass: 0.06
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj16
    shape: cylinder
    radius: 0.02
    height: 0.092
    position: [0.4945, -0.1675, 0.146]
    yaw: 2.473
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj17
    shape: cylinder
    radius: 0.0145
    height: 0.109
    position: [0.394, 0.3205, 0.1545]
    yaw: -0.254
    on: table
    mass: 0.075
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj18
    shape: box
    size: [0.033, 0.038, 0.065]
    position: [0.466, 0.286, 0.1325]
    yaw: 2.176
    on: table
    mass: 0.185
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj19
    shape: box
    size: [0.028, 0.041, 0.088]
    position: [0.3225, 0.177, 0.144]
    yaw: -2.446
    on: table
    mass: 0.11
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj20
    shape: box
    size: [0.032, 0.026, 0.114]
    position: [0.4005, -0.2985, 0.157]
    yaw: -2.096
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj21
    shape: box
    size: [0.026, 0.037, 0.112]
    position: [0.357, 0.2815, 0.156]
    yaw: -2.96
    on: table
    mass: 0.105
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj22
    shape: box
    size: [0.039, 0.027, 0.114]
    position: [0.2775, 0.2795, 0.157]
    yaw: 0.733
    on: table
    mass: 0.06
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj23
    shape: cylinder
    radius: 0.019
    height: 0.061
    position: [0.487, 0.164, 0.1305]
    yaw: 0.46
    on: table
    mass: 0.12
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj24
    shape: cylinder
    radius: 0.014
    height: 0.086
    position: [0.3675, 0.0905, 0.143]
    yaw: 1.262
    on: table
    mass: 0.155
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj25
    shape: box
    size: [0.025, 0.032, 0.102]
    position: [0.3845, 0.2305, 0.151]
    yaw: 2.337
    on: table
    mass: 0.12
    color: [0.2, 0.45, 0.85, 1]
goal:
  - (holding ?arm red)
