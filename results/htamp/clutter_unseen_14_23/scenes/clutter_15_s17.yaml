name: clutter_15_s17
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 15 objects, side grasps only; seed 17."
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
    height: 0.1
    position: [0.416, -0.023, 0.15]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.029, 0.026, 0.104]
    position: [0.481, -0.0135, 0.152]
    yaw: 0.142
    on: table
    mass: 0.07
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj02
    shape: cylinder
    radius: 0.0155
    height: 0.102
    position: [0.44, 0.0365, 0.151]
    yaw: 1.189
    on: table
    mass: 0.125
    color: [0.6, 0.6, 0.6, 1]
  - name: obj03
    shape: box
    size: [0.025, 0.026, 0.108]
    position: [0.3785, 0.0245, 0.154]
    yaw: 2.236
    on: table
    mass: 0.06
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj04
    shape: box
    size: [0.029, 0.039, 0.098]
    position: [0.3535, -0.032, 0.149]
    yaw: -3.000185307
    on: table
    mass: 0.145
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj05
    shape: cylinder
    radius: 0.019
    height: 0.115
    position: [0.39, -0.087, 0.1575]
    yaw: -1.952185307
    on: table
    mass: 0.125
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj06
    shape: box
    size: [0.038, 0.028, 0.093]
    position: [0.4565, -0.075, 0.1465]
    yaw: -0.9051853072
    on: table
    mass: 0.11
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj07
    shape: cylinder
    radius: 0.0175
    height: 0.063
    position: [0.433, 0.451, 0.1315]
    yaw: -2.682
    on: table
    mass: 0.075
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj08
    shape: box
    size: [0.039, 0.036, 0.065]
    position: [0.4435, -0.429, 0.1325]
    yaw: 3.065
    on: table
    mass: 0.125
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj09
    shape: cylinder
    radius: 0.016
    height: 0.065
    position: [0.5105, 0.416, 0.1325]
    yaw: 0.095
    on: table
    mass: 0.2
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj10
    shape: box
    size: [0.04, 0.037, 0.075]
    position: [0.509, -0.442, 0.1375]
    yaw: -0.099
    on: table
    mass: 0.11
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj11
    shape: box
    size: [0.029, 0.031, 0.105]
    position: [0.3885, 0.1625, 0.1525]
    yaw: -1.54
    on: table
    mass: 0.105
    color: [0.9, 0.55, 0.2, 1]
  - name: obj12
    shape: box
    size: [0.041, 0.042, 0.106]
    position: [0.2755, -0.139, 0.153]
    yaw: -2.56
    on: table
    mass: 0.17
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj13
    shape: box
    size: [0.038, 0.031, 0.074]
    position: [0.456, 0.292, 0.137]
    yaw: 2.056
    on: table
    mass: 0.08
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj14
    shape: cylinder
    radius: 0.019
    height: 0.095
    position: [0.3085, 0.2545, 0.1475]
    yaw: 0.145
    on: table
    mass: 0.135
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj15
    shape: box
    size: [0.03, 0.026, 0.118]
    position: [0.386, -0.281, 0.159]
    yaw: 1.21
    on: table
    mass: 0.195
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
