name: clutter_30_s21_v10
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 21, variant 10."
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
    height: 0.099
    position: [0.393, -0.025, 0.1495]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.014
    height: 0.109
    position: [0.4595, -0.004, 0.1545]
    yaw: 0.307
    on: table
    mass: 0.065
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj02
    shape: box
    size: [0.027, 0.029, 0.113]
    position: [0.419, 0.043, 0.1565]
    yaw: 1.205
    on: table
    mass: 0.105
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj03
    shape: box
    size: [0.034, 0.033, 0.095]
    position: [0.3555, 0.0385, 0.1475]
    yaw: 2.103
    on: table
    mass: 0.17
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj04
    shape: box
    size: [0.029, 0.028, 0.113]
    position: [0.319, -0.0145, 0.1565]
    yaw: 3
    on: table
    mass: 0.13
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj05
    shape: box
    size: [0.033, 0.035, 0.117]
    position: [0.3385, -0.0765, 0.1585]
    yaw: -2.385185307
    on: table
    mass: 0.2
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj06
    shape: box
    size: [0.026, 0.032, 0.088]
    position: [0.399, -0.097, 0.144]
    yaw: -1.488185307
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj07
    shape: cylinder
    radius: 0.0175
    height: 0.094
    position: [0.459, -0.069, 0.147]
    yaw: -0.5901853072
    on: table
    mass: 0.085
    color: [0.6, 0.6, 0.6, 1]
  - name: obj08
    shape: cylinder
    radius: 0.019
    height: 0.067
    position: [0.484, 0.416, 0.1335]
    yaw: -0.252
    on: table
    mass: 0.2
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj09
    shape: cylinder
    radius: 0.0195
    height: 0.069
    position: [0.5195, -0.436, 0.1345]
    yaw: -0.103
    on: table
    mass: 0.17
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj10
    shape: box
    size: [0.033, 0.03, 0.064]
    position: [0.4335, 0.4515, 0.132]
    yaw: 0.761
    on: table
    mass: 0.06
    color: [0.9, 0.55, 0.2, 1]
    features: [small, light]
  - name: obj11
    shape: box
    size: [0.033, 0.039, 0.065]
    position: [0.4395, -0.4565, 0.1325]
    yaw: 1.543
    on: table
    mass: 0.1
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj12
    shape: cylinder
    radius: 0.017
    height: 0.069
    position: [0.5195, 0.4555, 0.1345]
    yaw: -2.259
    on: table
    mass: 0.11
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj13
    shape: cylinder
    radius: 0.0165
    height: 0.079
    position: [0.427, -0.4125, 0.1395]
    yaw: -1.006
    on: table
    mass: 0.13
    color: [0.95, 0.8, 0.15, 1]
  - name: obj14
    shape: cylinder
    radius: 0.0175
    height: 0.113
    position: [0.4605, 0.2715, 0.1565]
    yaw: -1.016
    on: table
    mass: 0.085
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj15
    shape: cylinder
    radius: 0.0165
    height: 0.062
    position: [0.4475, -0.332, 0.131]
    yaw: 0.787
    on: table
    mass: 0.05
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj16
    shape: cylinder
    radius: 0.0195
    height: 0.079
    position: [0.386, 0.191, 0.1395]
    yaw: -2.635
    on: table
    mass: 0.13
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj17
    shape: cylinder
    radius: 0.018
    height: 0.084
    position: [0.476, -0.274, 0.142]
    yaw: 2.742
    on: table
    mass: 0.165
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj18
    shape: box
    size: [0.042, 0.035, 0.11]
    position: [0.3835, 0.3045, 0.155]
    yaw: 0.015
    on: table
    mass: 0.1
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj19
    shape: box
    size: [0.03, 0.036, 0.116]
    position: [0.3495, 0.2635, 0.158]
    yaw: -1.949
    on: table
    mass: 0.115
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj20
    shape: box
    size: [0.031, 0.038, 0.086]
    position: [0.317, -0.328, 0.143]
    yaw: 1.068
    on: table
    mass: 0.185
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj21
    shape: cylinder
    radius: 0.019
    height: 0.116
    position: [0.493, -0.1315, 0.158]
    yaw: -0.035
    on: table
    mass: 0.06
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj22
    shape: cylinder
    radius: 0.0135
    height: 0.062
    position: [0.259, -0.3365, 0.131]
    yaw: 0.918
    on: table
    mass: 0.08
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj23
    shape: cylinder
    radius: 0.02
    height: 0.062
    position: [0.4385, -0.1545, 0.131]
    yaw: 1.175
    on: table
    mass: 0.14
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj24
    shape: box
    size: [0.036, 0.033, 0.108]
    position: [0.4885, 0.1345, 0.154]
    yaw: 0.527
    on: table
    mass: 0.08
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj25
    shape: cylinder
    radius: 0.018
    height: 0.067
    position: [0.4485, 0.3165, 0.1335]
    yaw: 2.276
    on: table
    mass: 0.1
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj26
    shape: box
    size: [0.041, 0.035, 0.1]
    position: [0.416, -0.261, 0.15]
    yaw: 2.376
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj27
    shape: box
    size: [0.039, 0.035, 0.089]
    position: [0.4915, -0.221, 0.1445]
    yaw: 0.244
    on: table
    mass: 0.15
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj28
    shape: cylinder
    radius: 0.0125
    height: 0.109
    position: [0.364, -0.3415, 0.1545]
    yaw: 2.643
    on: table
    mass: 0.07
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj29
    shape: cylinder
    radius: 0.0145
    height: 0.09
    position: [0.3045, -0.2315, 0.145]
    yaw: 0.321
    on: table
    mass: 0.115
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj30
    shape: box
    size: [0.03, 0.031, 0.105]
    position: [0.4245, 0.1165, 0.1525]
    yaw: 2.514
    on: table
    mass: 0.155
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
goal:
  - (holding ?arm red)
