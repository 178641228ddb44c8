name: clutter_25_s12
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 12."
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
    height: 0.109
    position: [0.399, -0.022, 0.1545]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.033, 0.029, 0.087]
    position: [0.461, 0.0115, 0.1435]
    yaw: 0.492
    on: table
    mass: 0.155
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj02
    shape: box
    size: [0.03, 0.028, 0.092]
    position: [0.411, 0.044, 0.146]
    yaw: 1.389
    on: table
    mass: 0.14
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj03
    shape: cylinder
    radius: 0.0135
    height: 0.099
    position: [0.355, 0.0285, 0.1495]
    yaw: 2.287
    on: table
    mass: 0.11
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj04
    shape: box
    size: [0.032, 0.032, 0.117]
    position: [0.327, -0.025, 0.1585]
    yaw: -3.099185307
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj05
    shape: box
    size: [0.031, 0.027, 0.09]
    position: [0.359, -0.0765, 0.145]
    yaw: -2.201185307
    on: table
    mass: 0.185
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj06
    shape: box
    size: [0.028, 0.029, 0.105]
    position: [0.4165, -0.0855, 0.1525]
    yaw: -1.303185307
    on: table
    mass: 0.18
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj07
    shape: box
    size: [0.025, 0.027, 0.093]
    position: [0.4615, -0.049, 0.1465]
    yaw: -0.4061853072
    on: table
    mass: 0.065
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj08
    shape: box
    size: [0.036, 0.027, 0.065]
    position: [0.443, 0.432, 0.1325]
    yaw: 2.375
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj09
    shape: cylinder
    radius: 0.0205
    height: 0.075
    position: [0.4715, -0.4485, 0.1375]
    yaw: -2.723
    on: table
    mass: 0.125
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj10
    shape: box
    size: [0.03, 0.038, 0.063]
    position: [0.4965, 0.4505, 0.1315]
    yaw: 2.435
    on: table
    mass: 0.14
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj11
    shape: cylinder
    radius: 0.0185
    height: 0.065
    position: [0.5215, -0.4175, 0.1325]
    yaw: -1.128
    on: table
    mass: 0.1
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj12
    shape: cylinder
    radius: 0.017
    height: 0.104
    position: [0.475, 0.2645, 0.152]
    yaw: -0.705
    on: table
    mass: 0.06
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj13
    shape: cylinder
    radius: 0.0165
    height: 0.076
    position: [0.329, 0.233, 0.138]
    yaw: -0.515
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj14
    shape: cylinder
    radius: 0.016
    height: 0.092
    position: [0.417, 0.1935, 0.146]
    yaw: 1.625
    on: table
    mass: 0.105
    color: [0.95, 0.8, 0.15, 1]
  - name: obj15
    shape: cylinder
    radius: 0.013
    height: 0.098
    position: [0.4715, -0.11, 0.149]
    yaw: 2.591
    on: table
    mass: 0.16
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj16
    shape: box
    size: [0.033, 0.028, 0.091]
    position: [0.451, -0.268, 0.1455]
    yaw: 2.241
    on: table
    mass: 0.15
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj17
    shape: box
    size: [0.036, 0.032, 0.075]
    position: [0.476, -0.312, 0.1375]
    yaw: -0.623
    on: table
    mass: 0.12
    color: [0.95, 0.8, 0.15, 1]
  - name: obj18
    shape: cylinder
    radius: 0.02
    height: 0.119
    position: [0.4085, -0.156, 0.1595]
    yaw: -1.193
    on: table
    mass: 0.18
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj19
    shape: box
    size: [0.032, 0.03, 0.095]
    position: [0.3795, 0.323, 0.1475]
    yaw: 1.435
    on: table
    mass: 0.18
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj20
    shape: box
    size: [0.028, 0.039, 0.068]
    position: [0.419, 0.1, 0.134]
    yaw: 0.34
    on: table
    mass: 0.145
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj21
    shape: cylinder
    radius: 0.014
    height: 0.092
    position: [0.4775, -0.171, 0.146]
    yaw: -0.679
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj22
    shape: box
    size: [0.029, 0.027, 0.06]
    position: [0.3565, -0.307, 0.13]
    yaw: 1.274
    on: table
    mass: 0.115
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj23
    shape: cylinder
    radius: 0.019
    height: 0.088
    position: [0.3515, -0.209, 0.144]
    yaw: 0.644
    on: table
    mass: 0.1
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj24
    shape: box
    size: [0.04, 0.025, 0.104]
    position: [0.484, 0.112, 0.152]
    yaw: 1.557
    on: table
    mass: 0.145
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj25
    shape: cylinder
    radius: 0.0205
    height: 0.063
    position: [0.3725, 0.131, 0.1315]
    yaw: 1.261
    on: table
    mass: 0.085
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
goal:
  - (holding ?arm red)
