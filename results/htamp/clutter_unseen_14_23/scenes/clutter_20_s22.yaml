name: clutter_20_s22
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 22."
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
    height: 0.097
    position: [0.391, 0.024, 0.1485]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.037, 0.04, 0.089]
    position: [0.461, 0.026, 0.1445]
    yaw: 0.028
    on: table
    mass: 0.1
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj02
    shape: cylinder
    radius: 0.0185
    height: 0.115
    position: [0.4265, 0.0895, 0.1575]
    yaw: 1.075
    on: table
    mass: 0.17
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj03
    shape: box
    size: [0.029, 0.028, 0.086]
    position: [0.3555, 0.082, 0.143]
    yaw: 2.122
    on: table
    mass: 0.13
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj04
    shape: cylinder
    radius: 0.015
    height: 0.116
    position: [0.325, 0.022, 0.158]
    yaw: -3.113185307
    on: table
    mass: 0.12
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj05
    shape: cylinder
    radius: 0.0155
    height: 0.107
    position: [0.356, -0.0405, 0.1535]
    yaw: -2.066185307
    on: table
    mass: 0.115
    color: [0.95, 0.8, 0.15, 1]
  - name: obj06
    shape: box
    size: [0.035, 0.037, 0.097]
    position: [0.429, -0.038, 0.1485]
    yaw: -1.019185307
    on: table
    mass: 0.085
    color: [0.45, 0.3, 0.2, 1]
  - name: obj07
    shape: cylinder
    radius: 0.014
    height: 0.069
    position: [0.5005, 0.4355, 0.1345]
    yaw: -2.928
    on: table
    mass: 0.115
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj08
    shape: box
    size: [0.031, 0.03, 0.078]
    position: [0.429, -0.452, 0.139]
    yaw: 2.565
    on: table
    mass: 0.075
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj09
    shape: cylinder
    radius: 0.0155
    height: 0.068
    position: [0.459, 0.447, 0.134]
    yaw: -1.072
    on: table
    mass: 0.125
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj10
    shape: cylinder
    radius: 0.015
    height: 0.069
    position: [0.49, -0.412, 0.1345]
    yaw: 2.645
    on: table
    mass: 0.075
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj11
    shape: cylinder
    radius: 0.013
    height: 0.076
    position: [0.4545, -0.3465, 0.138]
    yaw: 0.872
    on: table
    mass: 0.155
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj12
    shape: box
    size: [0.041, 0.039, 0.082]
    position: [0.386, -0.271, 0.141]
    yaw: 2.254
    on: table
    mass: 0.105
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj13
    shape: cylinder
    radius: 0.017
    height: 0.083
    position: [0.389, -0.157, 0.1415]
    yaw: 2.662
    on: table
    mass: 0.05
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj14
    shape: cylinder
    radius: 0.015
    height: 0.084
    position: [0.4315, -0.1235, 0.142]
    yaw: 0.498
    on: table
    mass: 0.07
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj15
    shape: box
    size: [0.04, 0.034, 0.093]
    position: [0.3185, 0.318, 0.1465]
    yaw: 0.591
    on: table
    mass: 0.13
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj16
    shape: box
    size: [0.029, 0.026, 0.073]
    position: [0.4935, -0.1985, 0.1365]
    yaw: 0.058
    on: table
    mass: 0.2
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj17
    shape: cylinder
    radius: 0.0165
    height: 0.07
    position: [0.36, -0.222, 0.135]
    yaw: -2.312
    on: table
    mass: 0.145
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj18
    shape: box
    size: [0.031, 0.037, 0.063]
    position: [0.4325, -0.2945, 0.1315]
    yaw: -0.61
    on: table
    mass: 0.075
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj19
    shape: box
    size: [0.031, 0.031, 0.067]
    position: [0.435, -0.2045, 0.1335]
    yaw: 2.172
    on: table
    mass: 0.105
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj20
    shape: cylinder
    radius: 0.021
    height: 0.103
    position: [0.4475, 0.214, 0.1515]
    yaw: 2.662
    on: table
    mass: 0.065
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
goal:
  - (holding ?arm red)
