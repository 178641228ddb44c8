name: clutter_40_s18_v16
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 40 objects, side grasps only; seed 18, variant 16."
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
    radius: 0.021
    height: 0.106
    position: [0.411, 0.014, 0.153]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.035, 0.028, 0.089]
    position: [0.472, 0.049, 0.1445]
    yaw: 0.52
    on: table
    mass: 0.13
    color: [0.45, 0.3, 0.2, 1]
  - name: obj02
    shape: box
    size: [0.028, 0.026, 0.104]
    position: [0.4215, 0.082, 0.152]
    yaw: 1.417
    on: table
    mass: 0.135
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj03
    shape: cylinder
    radius: 0.0155
    height: 0.112
    position: [0.3675, 0.061, 0.156]
    yaw: 2.315
    on: table
    mass: 0.135
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj04
    shape: cylinder
    radius: 0.0175
    height: 0.119
    position: [0.345, 0.0095, 0.1595]
    yaw: -3.071185307
    on: table
    mass: 0.195
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj05
    shape: cylinder
    radius: 0.016
    height: 0.119
    position: [0.374, -0.04, 0.1595]
    yaw: -2.173185307
    on: table
    mass: 0.175
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj06
    shape: cylinder
    radius: 0.0165
    height: 0.117
    position: [0.4305, -0.0495, 0.1585]
    yaw: -1.275185307
    on: table
    mass: 0.12
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj07
    shape: box
    size: [0.027, 0.033, 0.117]
    position: [0.474, -0.011, 0.1585]
    yaw: -0.3781853072
    on: table
    mass: 0.095
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj08
    shape: box
    size: [0.038, 0.03, 0.069]
    position: [0.464, 0.421, 0.1345]
    yaw: -1.237
    on: table
    mass: 0.165
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj09
    shape: box
    size: [0.032, 0.032, 0.071]
    position: [0.4655, -0.4435, 0.1355]
    yaw: -1.358
    on: table
    mass: 0.16
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj10
    shape: box
    size: [0.029, 0.035, 0.079]
    position: [0.5165, 0.4435, 0.1395]
    yaw: -0.831
    on: table
    mass: 0.115
    color: [0.55, 0.35, 0.75, 1]
  - name: obj11
    shape: box
    size: [0.037, 0.035, 0.077]
    position: [0.5195, -0.4165, 0.1385]
    yaw: 1.645
    on: table
    mass: 0.125
    color: [0.2, 0.45, 0.85, 1]
  - name: obj12
    shape: box
    size: [0.041, 0.027, 0.067]
    position: [0.4195, 0.4495, 0.1335]
    yaw: 1.31
    on: table
    mass: 0.11
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj13
    shape: box
    size: [0.029, 0.042, 0.078]
    position: [0.4195, -0.4315, 0.139]
    yaw: -0.226
    on: table
    mass: 0.085
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj14
    shape: box
    size: [0.036, 0.036, 0.081]
    position: [0.408, 0.14, 0.1405]
    yaw: 0.006
    on: table
    mass: 0.08
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj15
    shape: box
    size: [0.041, 0.032, 0.079]
    position: [0.268, -0.276, 0.1395]
    yaw: -0.054
    on: table
    mass: 0.185
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj16
    shape: cylinder
    radius: 0.0165
    height: 0.089
    position: [0.462, 0.2985, 0.1445]
    yaw: 2.808
    on: table
    mass: 0.105
    color: [0.45, 0.3, 0.2, 1]
  - name: obj17
    shape: cylinder
    radius: 0.013
    height: 0.114
    position: [0.4885, -0.3005, 0.157]
    yaw: 3.139
    on: table
    mass: 0.155
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj18
    shape: cylinder
    radius: 0.0125
    height: 0.098
    position: [0.4035, -0.297, 0.149]
    yaw: 0.192
    on: table
    mass: 0.105
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj19
    shape: box
    size: [0.032, 0.029, 0.063]
    position: [0.392, -0.2405, 0.1315]
    yaw: 2.428
    on: table
    mass: 0.085
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj20
    shape: cylinder
    radius: 0.0135
    height: 0.083
    position: [0.429, -0.098, 0.1415]
    yaw: 1.789
    on: table
    mass: 0.06
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj21
    shape: box
    size: [0.034, 0.036, 0.082]
    position: [0.4375, -0.336, 0.141]
    yaw: 2.842
    on: table
    mass: 0.195
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj22
    shape: box
    size: [0.027, 0.04, 0.102]
    position: [0.446, -0.26, 0.151]
    yaw: 2.402
    on: table
    mass: 0.095
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj23
    shape: box
    size: [0.036, 0.035, 0.112]
    position: [0.3195, -0.313, 0.156]
    yaw: 0.48
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj24
    shape: box
    size: [0.038, 0.026, 0.115]
    position: [0.424, -0.1875, 0.1575]
    yaw: -1.113
    on: table
    mass: 0.09
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj25
    shape: cylinder
    radius: 0.013
    height: 0.111
    position: [0.34, 0.3005, 0.1555]
    yaw: -2.606
    on: table
    mass: 0.11
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj26
    shape: box
    size: [0.041, 0.041, 0.088]
    position: [0.2905, 0.3115, 0.144]
    yaw: 1.164
    on: table
    mass: 0.11
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj27
    shape: cylinder
    radius: 0.018
    height: 0.118
    position: [0.324, 0.226, 0.159]
    yaw: -1.334
    on: table
    mass: 0.15
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj28
    shape: cylinder
    radius: 0.0175
    height: 0.076
    position: [0.4865, 0.111, 0.138]
    yaw: -1.579
    on: table
    mass: 0.12
    color: [0.2, 0.45, 0.85, 1]
  - name: obj29
    shape: cylinder
    radius: 0.0125
    height: 0.079
    position: [0.234, 0.2835, 0.1395]
    yaw: -2.151
    on: table
    mass: 0.195
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj30
    shape: cylinder
    radius: 0.0165
    height: 0.107
    position: [0.4995, 0.245, 0.1535]
    yaw: -0.206
    on: table
    mass: 0.145
    color: [0.6, 0.6, 0.6, 1]
  - name: obj31
    shape: box
    size: [0.032, 0.028, 0.104]
    position: [0.3705, 0.34, 0.152]
    yaw: 1.805
    on: table
    mass: 0.12
    color: [0.6, 0.6, 0.6, 1]
  - name: obj32
    shape: cylinder
    radius: 0.0205
    height: 0.076
    position: [0.394, 0.2105, 0.138]
    yaw: 2.066
    on: table
    mass: 0.125
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj33
    shape: cylinder
    radius: 0.02
    height: 0.101
    position: [0.489, -0.1125, 0.1505]
    yaw: -1.855
    on: table
    mass: 0.08
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj34
    shape: box
    size: [0.026, 0.035, 0.119]
    position: [0.4965, 0.185, 0.1595]
    yaw: -2.362
    on: table
    mass: 0.135
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj35
    shape: box
    size: [0.041, 0.041, 0.068]
    position: [0.4785, -0.1835, 0.134]
    yaw: -2.265
    on: table
    mass: 0.12
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj36
    shape: box
    size: [0.04, 0.029, 0.081]
    position: [0.336, -0.245, 0.1405]
    yaw: 2.802
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj37
    shape: cylinder
    radius: 0.0195
    height: 0.097
    position: [0.4445, 0.188, 0.1485]
    yaw: -0.262
    on: table
    mass: 0.125
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj38
    shape: box
    size: [0.031, 0.025, 0.079]
    position: [0.399, 0.29, 0.1395]
    yaw: -2.966
    on: table
    mass: 0.105
    color: [0.9, 0.55, 0.2, 1]
  - name: obj39
    shape: cylinder
    radius: 0.0205
    height: 0.103
    position: [0.4465, 0.249, 0.1515]
    yaw: -0.415
    on: table
    mass: 0.155
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj40
    shape: box
    size: [0.041, 0.034, 0.106]
    position: [0.2485, -0.3315, 0.153]
    yaw: -1.841
    on: table
    mass: 0.145
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
goal:
  - (holding ?arm red)
