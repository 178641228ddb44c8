name: clutter_25_s19_v3
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 19, variant 3."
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
    height: 0.097
    position: [0.401, -0.013, 0.1485]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.028, 0.026, 0.086]
    position: [0.454, 0.027, 0.143]
    yaw: 0.65
    on: table
    mass: 0.11
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj02
    shape: box
    size: [0.033, 0.035, 0.119]
    position: [0.4025, 0.0575, 0.1595]
    yaw: 1.548
    on: table
    mass: 0.15
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj03
    shape: box
    size: [0.033, 0.028, 0.111]
    position: [0.3445, 0.034, 0.1555]
    yaw: 2.445
    on: table
    mass: 0.09
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj04
    shape: cylinder
    radius: 0.018
    height: 0.111
    position: [0.331, -0.0275, 0.1555]
    yaw: -2.940185307
    on: table
    mass: 0.175
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj05
    shape: box
    size: [0.035, 0.031, 0.113]
    position: [0.368, -0.078, 0.1565]
    yaw: -2.042185307
    on: table
    mass: 0.115
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj06
    shape: cylinder
    radius: 0.0175
    height: 0.112
    position: [0.4305, -0.0785, 0.156]
    yaw: -1.145185307
    on: table
    mass: 0.105
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj07
    shape: cylinder
    radius: 0.015
    height: 0.101
    position: [0.468, -0.03, 0.1505]
    yaw: -0.2471853072
    on: table
    mass: 0.165
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj08
    shape: box
    size: [0.038, 0.03, 0.066]
    position: [0.5025, 0.447, 0.133]
    yaw: -1.014
    on: table
    mass: 0.16
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj09
    shape: cylinder
    radius: 0.0165
    height: 0.071
    position: [0.4935, -0.456, 0.1355]
    yaw: 1.153
    on: table
    mass: 0.16
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj10
    shape: cylinder
    radius: 0.0145
    height: 0.066
    position: [0.4365, 0.46, 0.133]
    yaw: 1.868
    on: table
    mass: 0.05
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj11
    shape: cylinder
    radius: 0.016
    height: 0.075
    position: [0.4255, -0.4435, 0.1375]
    yaw: 3.092
    on: table
    mass: 0.155
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj12
    shape: box
    size: [0.028, 0.04, 0.066]
    position: [0.4125, -0.211, 0.133]
    yaw: -2.044
    on: table
    mass: 0.145
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj13
    shape: box
    size: [0.033, 0.04, 0.118]
    position: [0.3965, -0.2945, 0.159]
    yaw: -0.411
    on: table
    mass: 0.1
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj14
    shape: box
    size: [0.027, 0.035, 0.109]
    position: [0.4355, 0.1915, 0.1545]
    yaw: -1.246
    on: table
    mass: 0.115
    color: [0.15, 0.65, 0.3, 1]
  - name: obj15
    shape: cylinder
    radius: 0.018
    height: 0.101
    position: [0.448, 0.3135, 0.1505]
    yaw: -0.858
    on: table
    mass: 0.2
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj16
    shape: box
    size: [0.03, 0.025, 0.086]
    position: [0.339, 0.211, 0.143]
    yaw: 1.883
    on: table
    mass: 0.09
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj17
    shape: box
    size: [0.031, 0.038, 0.1]
    position: [0.335, -0.3185, 0.15]
    yaw: 0.565
    on: table
    mass: 0.09
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj18
    shape: box
    size: [0.036, 0.039, 0.06]
    position: [0.4505, -0.303, 0.13]
    yaw: 0.242
    on: table
    mass: 0.19
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj19
    shape: cylinder
    radius: 0.019
    height: 0.08
    position: [0.357, 0.1545, 0.14]
    yaw: -0.071
    on: table
    mass: 0.115
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj20
    shape: box
    size: [0.025, 0.036, 0.06]
    position: [0.455, -0.1275, 0.13]
    yaw: -1.851
    on: table
    mass: 0.055
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj21
    shape: box
    size: [0.039, 0.026, 0.091]
    position: [0.4665, 0.076, 0.1455]
    yaw: 2.096
    on: table
    mass: 0.2
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj22
    shape: box
    size: [0.038, 0.04, 0.066]
    position: [0.478, 0.1565, 0.133]
    yaw: 2.057
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj23
    shape: box
    size: [0.028, 0.03, 0.092]
    position: [0.3035, 0.3075, 0.146]
    yaw: -2.727
    on: table
    mass: 0.175
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj24
    shape: cylinder
    radius: 0.0145
    height: 0.062
    position: [0.4045, 0.149, 0.131]
    yaw: 2.036
    on: table
    mass: 0.055
    color: [0.9, 0.55, 0.2, 1]
    features: [small, light]
  - name: obj25
    shape: cylinder
    radius: 0.0175
    height: 0.095
    position: [0.482, -0.2555, 0.1475]
    yaw: 2.37
    on: table
    mass: 0.165
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
goal:
  - (holding ?arm red)
