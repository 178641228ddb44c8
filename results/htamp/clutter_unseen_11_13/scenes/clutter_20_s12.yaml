name: clutter_20_s12_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 12, variant 1."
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
    height: 0.103
    position: [0.383, 0.016, 0.1515]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.027, 0.036, 0.117]
    position: [0.4485, 0.018, 0.1585]
    yaw: 0.033
    on: table
    mass: 0.06
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj02
    shape: box
    size: [0.025, 0.026, 0.095]
    position: [0.411, 0.0685, 0.1475]
    yaw: 1.08
    on: table
    mass: 0.075
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj03
    shape: box
    size: [0.038, 0.032, 0.099]
    position: [0.3455, 0.076, 0.1495]
    yaw: 2.128
    on: table
    mass: 0.1
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj04
    shape: box
    size: [0.029, 0.036, 0.115]
    position: [0.3185, 0.014, 0.1575]
    yaw: -3.108185307
    on: table
    mass: 0.08
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj05
    shape: cylinder
    radius: 0.0175
    height: 0.104
    position: [0.3505, -0.0445, 0.152]
    yaw: -2.061185307
    on: table
    mass: 0.165
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj06
    shape: box
    size: [0.032, 0.03, 0.112]
    position: [0.419, -0.042, 0.156]
    yaw: -1.014185307
    on: table
    mass: 0.19
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj07
    shape: cylinder
    radius: 0.013
    height: 0.078
    position: [0.527, 0.4245, 0.139]
    yaw: 2.535
    on: table
    mass: 0.16
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj08
    shape: cylinder
    radius: 0.016
    height: 0.064
    position: [0.5015, -0.4465, 0.132]
    yaw: -0.131
    on: table
    mass: 0.12
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj09
    shape: box
    size: [0.034, 0.04, 0.073]
    position: [0.447, 0.4205, 0.1365]
    yaw: 2.028
    on: table
    mass: 0.075
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj10
    shape: box
    size: [0.033, 0.041, 0.08]
    position: [0.421, -0.437, 0.14]
    yaw: 0.238
    on: table
    mass: 0.15
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj11
    shape: box
    size: [0.032, 0.027, 0.11]
    position: [0.3385, 0.2415, 0.155]
    yaw: 2.009
    on: table
    mass: 0.175
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj12
    shape: cylinder
    radius: 0.0155
    height: 0.117
    position: [0.411, -0.0925, 0.1585]
    yaw: 2.486
    on: table
    mass: 0.055
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj13
    shape: box
    size: [0.041, 0.04, 0.098]
    position: [0.397, 0.2345, 0.149]
    yaw: -1.215
    on: table
    mass: 0.15
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj14
    shape: cylinder
    radius: 0.013
    height: 0.118
    position: [0.3715, -0.1915, 0.159]
    yaw: 2.174
    on: table
    mass: 0.175
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj15
    shape: box
    size: [0.033, 0.035, 0.072]
    position: [0.243, -0.301, 0.136]
    yaw: 0.127
    on: table
    mass: 0.055
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj16
    shape: box
    size: [0.041, 0.033, 0.071]
    position: [0.4045, -0.259, 0.1355]
    yaw: 0.342
    on: table
    mass: 0.185
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj17
    shape: cylinder
    radius: 0.0195
    height: 0.091
    position: [0.487, -0.263, 0.1455]
    yaw: -2.862
    on: table
    mass: 0.065
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj18
    shape: cylinder
    radius: 0.015
    height: 0.081
    position: [0.3, -0.2935, 0.1405]
    yaw: -1.801
    on: table
    mass: 0.17
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj19
    shape: cylinder
    radius: 0.013
    height: 0.106
    position: [0.4945, -0.147, 0.153]
    yaw: 2.174
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj20
    shape: box
    size: [0.029, 0.04, 0.08]
    position: [0.435, -0.3125, 0.14]
    yaw: 1.329
    on: table
    mass: 0.2
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
