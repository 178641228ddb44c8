name: clutter_35_s9_v5
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 9, variant 5."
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
    radius: 0.02
    height: 0.11
    position: [0.39, 0.013, 0.155]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0165
    height: 0.089
    position: [0.4575, 0.026, 0.1445]
    yaw: 0.187
    on: table
    mass: 0.085
    color: [0.2, 0.7, 0.75, 1]
  - name: obj02
    shape: box
    size: [0.028, 0.035, 0.103]
    position: [0.423, 0.0755, 0.1515]
    yaw: 1.085
    on: table
    mass: 0.18
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj03
    shape: box
    size: [0.025, 0.03, 0.108]
    position: [0.365, 0.0705, 0.154]
    yaw: 1.982
    on: table
    mass: 0.06
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj04
    shape: cylinder
    radius: 0.017
    height: 0.117
    position: [0.32, 0.032, 0.1585]
    yaw: 2.88
    on: table
    mass: 0.1
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj05
    shape: cylinder
    radius: 0.0145
    height: 0.1
    position: [0.3335, -0.029, 0.15]
    yaw: -2.506185307
    on: table
    mass: 0.19
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj06
    shape: box
    size: [0.036, 0.032, 0.085]
    position: [0.387, -0.0625, 0.1425]
    yaw: -1.608185307
    on: table
    mass: 0.16
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj07
    shape: box
    size: [0.035, 0.029, 0.104]
    position: [0.4415, -0.0315, 0.152]
    yaw: -0.7101853072
    on: table
    mass: 0.1
    color: [0.95, 0.8, 0.15, 1]
  - name: obj08
    shape: cylinder
    radius: 0.0175
    height: 0.06
    position: [0.4195, 0.4135, 0.13]
    yaw: -0.247
    on: table
    mass: 0.195
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj09
    shape: cylinder
    radius: 0.014
    height: 0.079
    position: [0.5055, -0.4545, 0.1395]
    yaw: 0.964
    on: table
    mass: 0.12
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj10
    shape: box
    size: [0.033, 0.031, 0.072]
    position: [0.4415, 0.456, 0.136]
    yaw: -1.721
    on: table
    mass: 0.11
    color: [0.55, 0.35, 0.75, 1]
  - name: obj11
    shape: cylinder
    radius: 0.0185
    height: 0.07
    position: [0.4705, -0.4175, 0.135]
    yaw: 0.094
    on: table
    mass: 0.165
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj12
    shape: box
    size: [0.031, 0.036, 0.078]
    position: [0.4915, 0.439, 0.139]
    yaw: 1.659
    on: table
    mass: 0.09
    color: [0.15, 0.65, 0.3, 1]
  - name: obj13
    shape: box
    size: [0.032, 0.039, 0.079]
    position: [0.4185, -0.453, 0.1395]
    yaw: -0.051
    on: table
    mass: 0.1
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj14
    shape: box
    size: [0.033, 0.036, 0.077]
    position: [0.4065, -0.1285, 0.1385]
    yaw: -2.941
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj15
    shape: box
    size: [0.026, 0.042, 0.093]
    position: [0.4525, 0.295, 0.1465]
    yaw: 1.486
    on: table
    mass: 0.105
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj16
    shape: box
    size: [0.028, 0.036, 0.061]
    position: [0.4985, -0.2645, 0.1305]
    yaw: -1.608
    on: table
    mass: 0.15
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj17
    shape: cylinder
    radius: 0.0205
    height: 0.075
    position: [0.3175, 0.318, 0.1375]
    yaw: 1.501
    on: table
    mass: 0.195
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj18
    shape: box
    size: [0.039, 0.032, 0.096]
    position: [0.4595, 0.1725, 0.148]
    yaw: 1.572
    on: table
    mass: 0.07
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj19
    shape: box
    size: [0.028, 0.033, 0.07]
    position: [0.3325, -0.295, 0.135]
    yaw: -1.336
    on: table
    mass: 0.145
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj20
    shape: box
    size: [0.032, 0.04, 0.092]
    position: [0.388, -0.338, 0.146]
    yaw: -1.583
    on: table
    mass: 0.105
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj21
    shape: box
    size: [0.038, 0.028, 0.095]
    position: [0.45, -0.336, 0.1475]
    yaw: -0.737
    on: table
    mass: 0.07
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj22
    shape: box
    size: [0.026, 0.027, 0.084]
    position: [0.307, -0.153, 0.142]
    yaw: -0.941
    on: table
    mass: 0.06
    color: [0.9, 0.55, 0.2, 1]
    features: [small, light]
  - name: obj23
    shape: box
    size: [0.037, 0.028, 0.093]
    position: [0.4695, 0.1045, 0.1465]
    yaw: 2.68
    on: table
    mass: 0.17
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj24
    shape: box
    size: [0.039, 0.031, 0.098]
    position: [0.448, -0.093, 0.149]
    yaw: 1.945
    on: table
    mass: 0.075
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj25
    shape: cylinder
    radius: 0.014
    height: 0.086
    position: [0.5, 0.1825, 0.143]
    yaw: -2.185
    on: table
    mass: 0.075
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj26
    shape: box
    size: [0.027, 0.032, 0.071]
    position: [0.257, -0.224, 0.1355]
    yaw: -0.429
    on: table
    mass: 0.185
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj27
    shape: box
    size: [0.037, 0.028, 0.113]
    position: [0.404, -0.228, 0.1565]
    yaw: 2.192
    on: table
    mass: 0.19
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj28
    shape: cylinder
    radius: 0.013
    height: 0.083
    position: [0.391, 0.2725, 0.1415]
    yaw: -1.751
    on: table
    mass: 0.055
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj29
    shape: box
    size: [0.03, 0.028, 0.11]
    position: [0.4745, 0.235, 0.155]
    yaw: 0.161
    on: table
    mass: 0.185
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj30
    shape: cylinder
    radius: 0.015
    height: 0.098
    position: [0.3585, -0.136, 0.149]
    yaw: -1.657
    on: table
    mass: 0.105
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj31
    shape: box
    size: [0.034, 0.036, 0.105]
    position: [0.319, -0.2125, 0.1525]
    yaw: -0.372
    on: table
    mass: 0.125
    color: [0.95, 0.8, 0.15, 1]
  - name: obj32
    shape: box
    size: [0.036, 0.035, 0.109]
    position: [0.2495, -0.3005, 0.1545]
    yaw: 1.744
    on: table
    mass: 0.17
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj33
    shape: box
    size: [0.041, 0.037, 0.072]
    position: [0.478, -0.143, 0.136]
    yaw: 2.796
    on: table
    mass: 0.14
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj34
    shape: cylinder
    radius: 0.0145
    height: 0.076
    position: [0.457, -0.2215, 0.138]
    yaw: 1.416
    on: table
    mass: 0.115
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj35
    shape: box
    size: [0.034, 0.036, 0.071]
    position: [0.409, 0.1945, 0.1355]
    yaw: 0.071
    on: table
    mass: 0.155
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
goal:
  - (holding ?arm red)
