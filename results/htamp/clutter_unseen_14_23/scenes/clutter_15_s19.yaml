name: clutter_15_s19
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 15 objects, side grasps only; seed 19."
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
    height: 0.104
    position: [0.406, -0.025, 0.152]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0125
    height: 0.1
    position: [0.4475, 0.0175, 0.15]
    yaw: 0.796
    on: table
    mass: 0.19
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj02
    shape: box
    size: [0.04, 0.038, 0.118]
    position: [0.387, 0.0425, 0.159]
    yaw: 1.843
    on: table
    mass: 0.16
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj03
    shape: box
    size: [0.035, 0.03, 0.098]
    position: [0.345, -0.0095, 0.149]
    yaw: 2.89
    on: table
    mass: 0.095
    color: [0.55, 0.35, 0.75, 1]
  - name: obj04
    shape: cylinder
    radius: 0.016
    height: 0.115
    position: [0.362, -0.07, 0.1575]
    yaw: -2.345185307
    on: table
    mass: 0.085
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj05
    shape: box
    size: [0.035, 0.037, 0.089]
    position: [0.424, -0.089, 0.1445]
    yaw: -1.298185307
    on: table
    mass: 0.195
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj06
    shape: box
    size: [0.036, 0.027, 0.092]
    position: [0.4685, -0.041, 0.146]
    yaw: -0.2511853072
    on: table
    mass: 0.07
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj07
    shape: box
    size: [0.035, 0.033, 0.08]
    position: [0.4205, 0.4505, 0.14]
    yaw: -1.616
    on: table
    mass: 0.155
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj08
    shape: box
    size: [0.034, 0.041, 0.076]
    position: [0.497, -0.4285, 0.138]
    yaw: -2.912
    on: table
    mass: 0.135
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj09
    shape: box
    size: [0.028, 0.04, 0.067]
    position: [0.471, 0.4475, 0.1335]
    yaw: 0.212
    on: table
    mass: 0.13
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj10
    shape: box
    size: [0.033, 0.04, 0.065]
    position: [0.4355, -0.449, 0.1325]
    yaw: -0.343
    on: table
    mass: 0.165
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj11
    shape: cylinder
    radius: 0.0205
    height: 0.062
    position: [0.351, -0.313, 0.131]
    yaw: 2.727
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj12
    shape: cylinder
    radius: 0.0205
    height: 0.116
    position: [0.499, 0.2315, 0.158]
    yaw: 0.208
    on: table
    mass: 0.16
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj13
    shape: box
    size: [0.038, 0.03, 0.083]
    position: [0.4885, 0.295, 0.1415]
    yaw: -0.309
    on: table
    mass: 0.185
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj14
    shape: box
    size: [0.028, 0.035, 0.115]
    position: [0.416, -0.1575, 0.1575]
    yaw: 0.439
    on: table
    mass: 0.15
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj15
    shape: cylinder
    radius: 0.014
    height: 0.112
    position: [0.437, 0.315, 0.156]
    yaw: -1.006
    on: table
    mass: 0.185
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
