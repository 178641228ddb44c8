name: clutter_20_s3
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 3."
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
    radius: 0.0205
    height: 0.11
    position: [0.394, -0.027, 0.155]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.039, 0.033, 0.115]
    position: [0.462, -0.0255, 0.1575]
    yaw: 0.022
    on: table
    mass: 0.14
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj02
    shape: box
    size: [0.028, 0.038, 0.114]
    position: [0.4265, 0.0325, 0.157]
    yaw: 1.07
    on: table
    mass: 0.14
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj03
    shape: box
    size: [0.035, 0.035, 0.093]
    position: [0.3565, 0.035, 0.1465]
    yaw: 2.117
    on: table
    mass: 0.15
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj04
    shape: box
    size: [0.029, 0.037, 0.118]
    position: [0.33, -0.0285, 0.159]
    yaw: -3.119185307
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj05
    shape: cylinder
    radius: 0.014
    height: 0.096
    position: [0.362, -0.0855, 0.148]
    yaw: -2.072185307
    on: table
    mass: 0.075
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj06
    shape: box
    size: [0.035, 0.025, 0.118]
    position: [0.432, -0.0895, 0.159]
    yaw: -1.025185307
    on: table
    mass: 0.09
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj07
    shape: cylinder
    radius: 0.016
    height: 0.061
    position: [0.508, 0.443, 0.1305]
    yaw: -2.744
    on: table
    mass: 0.09
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj08
    shape: cylinder
    radius: 0.0135
    height: 0.075
    position: [0.485, -0.4585, 0.1375]
    yaw: -0.953
    on: table
    mass: 0.16
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj09
    shape: cylinder
    radius: 0.016
    height: 0.068
    position: [0.477, 0.4145, 0.134]
    yaw: 1.624
    on: table
    mass: 0.11
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj10
    shape: cylinder
    radius: 0.0155
    height: 0.071
    position: [0.44, -0.4425, 0.1355]
    yaw: 2.565
    on: table
    mass: 0.135
    color: [0.95, 0.8, 0.15, 1]
  - name: obj11
    shape: box
    size: [0.038, 0.027, 0.085]
    position: [0.399, 0.195, 0.1425]
    yaw: 0.841
    on: table
    mass: 0.055
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj12
    shape: box
    size: [0.026, 0.029, 0.11]
    position: [0.493, 0.0915, 0.155]
    yaw: 0.13
    on: table
    mass: 0.12
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj13
    shape: cylinder
    radius: 0.015
    height: 0.118
    position: [0.501, 0.228, 0.159]
    yaw: -1.95
    on: table
    mass: 0.105
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj14
    shape: box
    size: [0.027, 0.026, 0.107]
    position: [0.3245, 0.2365, 0.1535]
    yaw: -0.134
    on: table
    mass: 0.16
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj15
    shape: cylinder
    radius: 0.017
    height: 0.113
    position: [0.4425, 0.283, 0.1565]
    yaw: 1.4
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj16
    shape: cylinder
    radius: 0.016
    height: 0.092
    position: [0.484, 0.0355, 0.146]
    yaw: 1.901
    on: table
    mass: 0.14
    color: [0.15, 0.65, 0.3, 1]
  - name: obj17
    shape: box
    size: [0.029, 0.04, 0.113]
    position: [0.494, -0.312, 0.1565]
    yaw: -2.75
    on: table
    mass: 0.13
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj18
    shape: box
    size: [0.037, 0.04, 0.105]
    position: [0.407, 0.1275, 0.1525]
    yaw: 1.704
    on: table
    mass: 0.175
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj19
    shape: cylinder
    radius: 0.0195
    height: 0.081
    position: [0.373, -0.2695, 0.1405]
    yaw: -3.079
    on: table
    mass: 0.145
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj20
    shape: box
    size: [0.029, 0.029, 0.062]
    position: [0.243, -0.1305, 0.131]
    yaw: 0.221
    on: table
    mass: 0.13
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
goal:
  - (holding ?arm red)
