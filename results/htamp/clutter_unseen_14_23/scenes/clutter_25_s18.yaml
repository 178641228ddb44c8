name: clutter_25_s18_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 18, variant 1."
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
    radius: 0.018
    height: 0.108
    position: [0.417, -0.022, 0.154]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.036, 0.03, 0.095]
    position: [0.48, 0.013, 0.1475]
    yaw: 0.505
    on: table
    mass: 0.105
    color: [0.9, 0.55, 0.2, 1]
  - name: obj02
    shape: box
    size: [0.029, 0.028, 0.109]
    position: [0.4295, 0.0515, 0.1545]
    yaw: 1.403
    on: table
    mass: 0.075
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj03
    shape: box
    size: [0.028, 0.027, 0.091]
    position: [0.3695, 0.031, 0.1455]
    yaw: 2.3
    on: table
    mass: 0.075
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj04
    shape: cylinder
    radius: 0.0165
    height: 0.113
    position: [0.3415, -0.0265, 0.1565]
    yaw: -3.085185307
    on: table
    mass: 0.075
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj05
    shape: cylinder
    radius: 0.0165
    height: 0.099
    position: [0.377, -0.078, 0.1495]
    yaw: -2.188185307
    on: table
    mass: 0.075
    color: [0.2, 0.45, 0.85, 1]
    features: [light]
  - name: obj06
    shape: cylinder
    radius: 0.017
    height: 0.086
    position: [0.438, -0.0945, 0.143]
    yaw: -1.290185307
    on: table
    mass: 0.09
    color: [0.2, 0.7, 0.75, 1]
  - name: obj07
    shape: box
    size: [0.026, 0.036, 0.113]
    position: [0.482, -0.049, 0.1565]
    yaw: -0.3921853072
    on: table
    mass: 0.135
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj08
    shape: cylinder
    radius: 0.018
    height: 0.075
    position: [0.5, 0.433, 0.1375]
    yaw: -0.316
    on: table
    mass: 0.155
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj09
    shape: box
    size: [0.041, 0.041, 0.075]
    position: [0.504, -0.4505, 0.1375]
    yaw: 3.126
    on: table
    mass: 0.19
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj10
    shape: box
    size: [0.032, 0.033, 0.075]
    position: [0.4495, 0.4155, 0.1375]
    yaw: -3.139
    on: table
    mass: 0.17
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj11
    shape: cylinder
    radius: 0.0155
    height: 0.064
    position: [0.432, -0.4205, 0.132]
    yaw: 0.316
    on: table
    mass: 0.16
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj12
    shape: cylinder
    radius: 0.0175
    height: 0.099
    position: [0.4785, -0.157, 0.1495]
    yaw: 1.541
    on: table
    mass: 0.17
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj13
    shape: cylinder
    radius: 0.0165
    height: 0.104
    position: [0.4945, -0.3165, 0.152]
    yaw: -0.087
    on: table
    mass: 0.115
    color: [0.55, 0.35, 0.75, 1]
  - name: obj14
    shape: box
    size: [0.027, 0.033, 0.075]
    position: [0.4055, -0.2385, 0.1375]
    yaw: -0.579
    on: table
    mass: 0.18
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj15
    shape: cylinder
    radius: 0.017
    height: 0.081
    position: [0.4805, 0.121, 0.1405]
    yaw: 0.247
    on: table
    mass: 0.095
    color: [0.15, 0.65, 0.3, 1]
  - name: obj16
    shape: box
    size: [0.034, 0.036, 0.097]
    position: [0.399, 0.191, 0.1485]
    yaw: -0.86
    on: table
    mass: 0.055
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj17
    shape: box
    size: [0.036, 0.035, 0.11]
    position: [0.4915, -0.2135, 0.155]
    yaw: 3.066
    on: table
    mass: 0.05
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj18
    shape: cylinder
    radius: 0.0135
    height: 0.087
    position: [0.334, 0.2985, 0.1435]
    yaw: -2.545
    on: table
    mass: 0.185
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj19
    shape: box
    size: [0.03, 0.038, 0.069]
    position: [0.325, 0.204, 0.1345]
    yaw: 1.891
    on: table
    mass: 0.1
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj20
    shape: cylinder
    radius: 0.0125
    height: 0.095
    position: [0.239, -0.147, 0.1475]
    yaw: -2.078
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj21
    shape: cylinder
    radius: 0.0165
    height: 0.094
    position: [0.378, -0.305, 0.147]
    yaw: -1.5
    on: table
    mass: 0.155
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj22
    shape: box
    size: [0.037, 0.034, 0.119]
    position: [0.4385, -0.2765, 0.1595]
    yaw: -0.768
    on: table
    mass: 0.115
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj23
    shape: cylinder
    radius: 0.014
    height: 0.083
    position: [0.4595, 0.2235, 0.1415]
    yaw: -2.576
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj24
    shape: cylinder
    radius: 0.0155
    height: 0.11
    position: [0.3565, 0.34, 0.155]
    yaw: 1.124
    on: table
    mass: 0.145
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj25
    shape: cylinder
    radius: 0.0165
    height: 0.087
    position: [0.4825, 0.3265, 0.1435]
    yaw: -0.253
    on: table
    mass: 0.155
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
goal:
  - (holding ?arm red)
