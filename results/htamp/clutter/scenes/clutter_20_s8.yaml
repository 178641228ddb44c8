name: clutter_20_s8_v2
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 8, variant 2."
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
    height: 0.096
    position: [0.409, 0.03, 0.148]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.019
    height: 0.093
    position: [0.467, 0.074, 0.1465]
    yaw: 0.649
    on: table
    mass: 0.13
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj02
    shape: box
    size: [0.027, 0.027, 0.087]
    position: [0.4005, 0.0955, 0.1435]
    yaw: 1.696
    on: table
    mass: 0.1
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj03
    shape: cylinder
    radius: 0.0175
    height: 0.098
    position: [0.3475, 0.056, 0.149]
    yaw: 2.743
    on: table
    mass: 0.06
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj04
    shape: box
    size: [0.028, 0.036, 0.115]
    position: [0.3605, -0.007, 0.1575]
    yaw: -2.492185307
    on: table
    mass: 0.06
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj05
    shape: box
    size: [0.038, 0.029, 0.116]
    position: [0.418, -0.04, 0.158]
    yaw: -1.445185307
    on: table
    mass: 0.2
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj06
    shape: box
    size: [0.028, 0.029, 0.089]
    position: [0.467, 0.0055, 0.1445]
    yaw: -0.3981853072
    on: table
    mass: 0.07
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj07
    shape: cylinder
    radius: 0.016
    height: 0.064
    position: [0.5065, 0.429, 0.132]
    yaw: -0.4
    on: table
    mass: 0.11
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj08
    shape: cylinder
    radius: 0.017
    height: 0.066
    position: [0.4835, -0.4475, 0.133]
    yaw: 2.78
    on: table
    mass: 0.125
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj09
    shape: box
    size: [0.029, 0.025, 0.061]
    position: [0.439, 0.4095, 0.1305]
    yaw: 3.122
    on: table
    mass: 0.065
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj10
    shape: cylinder
    radius: 0.016
    height: 0.063
    position: [0.4225, -0.424, 0.1315]
    yaw: -3.093
    on: table
    mass: 0.11
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj11
    shape: box
    size: [0.028, 0.041, 0.107]
    position: [0.4355, 0.3095, 0.1535]
    yaw: 1.647
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj12
    shape: cylinder
    radius: 0.016
    height: 0.112
    position: [0.3885, -0.0895, 0.156]
    yaw: -0.277
    on: table
    mass: 0.075
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj13
    shape: box
    size: [0.032, 0.026, 0.078]
    position: [0.494, -0.2985, 0.139]
    yaw: -0.279
    on: table
    mass: 0.075
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj14
    shape: box
    size: [0.032, 0.029, 0.115]
    position: [0.2545, -0.2195, 0.1575]
    yaw: 2.749
    on: table
    mass: 0.105
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj15
    shape: cylinder
    radius: 0.014
    height: 0.097
    position: [0.328, 0.2305, 0.1485]
    yaw: 2.471
    on: table
    mass: 0.1
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj16
    shape: box
    size: [0.027, 0.039, 0.094]
    position: [0.2945, 0.2775, 0.147]
    yaw: 1.155
    on: table
    mass: 0.1
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj17
    shape: cylinder
    radius: 0.0205
    height: 0.093
    position: [0.4125, 0.233, 0.1465]
    yaw: 0.252
    on: table
    mass: 0.065
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj18
    shape: cylinder
    radius: 0.0135
    height: 0.06
    position: [0.3365, -0.177, 0.13]
    yaw: -2.113
    on: table
    mass: 0.16
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj19
    shape: box
    size: [0.034, 0.032, 0.066]
    position: [0.451, -0.2215, 0.133]
    yaw: 1.151
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj20
    shape: cylinder
    radius: 0.015
    height: 0.111
    position: [0.3485, -0.2545, 0.1555]
    yaw: -1.339
    on: table
    mass: 0.14
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
goal:
  - (holding ?arm red)
