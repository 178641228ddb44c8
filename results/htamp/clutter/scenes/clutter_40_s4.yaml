name: clutter_40_s4_v19
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 40 objects, side grasps only; seed 4, variant 19."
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
    height: 0.104
    position: [0.385, 0.001, 0.152]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.03, 0.031, 0.095]
    position: [0.447, 0.031, 0.1475]
    yaw: 0.452
    on: table
    mass: 0.19
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj02
    shape: box
    size: [0.034, 0.029, 0.111]
    position: [0.401, 0.073, 0.1555]
    yaw: 1.349
    on: table
    mass: 0.105
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj03
    shape: box
    size: [0.035, 0.029, 0.101]
    position: [0.337, 0.0605, 0.1505]
    yaw: 2.247
    on: table
    mass: 0.05
    color: [0.6, 0.6, 0.6, 1]
    features: [light]
  - name: obj04
    shape: box
    size: [0.035, 0.033, 0.1]
    position: [0.311, 0.001, 0.15]
    yaw: -3.138185307
    on: table
    mass: 0.115
    color: [0.2, 0.45, 0.85, 1]
  - name: obj05
    shape: cylinder
    radius: 0.016
    height: 0.117
    position: [0.3385, -0.0575, 0.1585]
    yaw: -2.241185307
    on: table
    mass: 0.155
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj06
    shape: box
    size: [0.031, 0.034, 0.105]
    position: [0.4005, -0.065, 0.1525]
    yaw: -1.343185307
    on: table
    mass: 0.135
    color: [0.55, 0.35, 0.75, 1]
  - name: obj07
    shape: box
    size: [0.036, 0.031, 0.117]
    position: [0.454, -0.032, 0.1585]
    yaw: -0.4461853072
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj08
    shape: cylinder
    radius: 0.021
    height: 0.061
    position: [0.4805, 0.418, 0.1305]
    yaw: -2.028
    on: table
    mass: 0.2
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj09
    shape: box
    size: [0.029, 0.039, 0.063]
    position: [0.441, -0.43, 0.1315]
    yaw: 0.86
    on: table
    mass: 0.14
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj10
    shape: box
    size: [0.033, 0.035, 0.063]
    position: [0.424, 0.4545, 0.1315]
    yaw: 1.625
    on: table
    mass: 0.145
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj11
    shape: cylinder
    radius: 0.0155
    height: 0.063
    position: [0.482, -0.4575, 0.1315]
    yaw: -0.227
    on: table
    mass: 0.08
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj12
    shape: cylinder
    radius: 0.0155
    height: 0.073
    position: [0.5235, 0.4515, 0.1365]
    yaw: 0.628
    on: table
    mass: 0.155
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj13
    shape: cylinder
    radius: 0.0175
    height: 0.065
    position: [0.5155, -0.4235, 0.1325]
    yaw: -3.047
    on: table
    mass: 0.1
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj14
    shape: cylinder
    radius: 0.0185
    height: 0.067
    position: [0.45, 0.2185, 0.1335]
    yaw: 0.276
    on: table
    mass: 0.145
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj15
    shape: box
    size: [0.034, 0.033, 0.09]
    position: [0.36, -0.272, 0.145]
    yaw: 0.23
    on: table
    mass: 0.085
    color: [0.95, 0.8, 0.15, 1]
  - name: obj16
    shape: cylinder
    radius: 0.015
    height: 0.117
    position: [0.378, 0.2695, 0.1585]
    yaw: -0.442
    on: table
    mass: 0.055
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj17
    shape: box
    size: [0.028, 0.035, 0.118]
    position: [0.3245, 0.2325, 0.159]
    yaw: 1.537
    on: table
    mass: 0.165
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj18
    shape: box
    size: [0.036, 0.029, 0.063]
    position: [0.373, -0.2185, 0.1315]
    yaw: 2.188
    on: table
    mass: 0.1
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj19
    shape: cylinder
    radius: 0.02
    height: 0.085
    position: [0.407, 0.3335, 0.1425]
    yaw: 1.732
    on: table
    mass: 0.14
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj20
    shape: box
    size: [0.031, 0.041, 0.097]
    position: [0.435, -0.1715, 0.1485]
    yaw: -1.486
    on: table
    mass: 0.085
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj21
    shape: cylinder
    radius: 0.0175
    height: 0.069
    position: [0.4765, -0.2415, 0.1345]
    yaw: 2.777
    on: table
    mass: 0.06
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj22
    shape: box
    size: [0.031, 0.036, 0.089]
    position: [0.311, -0.2475, 0.1445]
    yaw: -0.707
    on: table
    mass: 0.075
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj23
    shape: cylinder
    radius: 0.019
    height: 0.096
    position: [0.449, 0.138, 0.148]
    yaw: 0.309
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj24
    shape: box
    size: [0.033, 0.04, 0.114]
    position: [0.421, -0.252, 0.157]
    yaw: -0.402
    on: table
    mass: 0.155
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj25
    shape: cylinder
    radius: 0.0125
    height: 0.095
    position: [0.4935, -0.1345, 0.1475]
    yaw: 0.815
    on: table
    mass: 0.075
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj26
    shape: cylinder
    radius: 0.02
    height: 0.093
    position: [0.4675, 0.319, 0.1465]
    yaw: 0.003
    on: table
    mass: 0.2
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj27
    shape: cylinder
    radius: 0.016
    height: 0.062
    position: [0.3985, 0.185, 0.131]
    yaw: 2.022
    on: table
    mass: 0.13
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj28
    shape: box
    size: [0.035, 0.028, 0.062]
    position: [0.417, -0.118, 0.131]
    yaw: -2.445
    on: table
    mass: 0.145
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj29
    shape: box
    size: [0.026, 0.03, 0.106]
    position: [0.267, 0.322, 0.153]
    yaw: -3.067
    on: table
    mass: 0.13
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj30
    shape: box
    size: [0.037, 0.032, 0.068]
    position: [0.2775, -0.3055, 0.134]
    yaw: -0.831
    on: table
    mass: 0.195
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj31
    shape: cylinder
    radius: 0.013
    height: 0.113
    position: [0.4945, 0.1575, 0.1565]
    yaw: 0.96
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj32
    shape: box
    size: [0.031, 0.033, 0.078]
    position: [0.315, 0.3155, 0.139]
    yaw: -2.95
    on: table
    mass: 0.105
    color: [0.2, 0.45, 0.85, 1]
  - name: obj33
    shape: box
    size: [0.036, 0.038, 0.105]
    position: [0.4965, 0.085, 0.1525]
    yaw: 0.184
    on: table
    mass: 0.105
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj34
    shape: box
    size: [0.029, 0.032, 0.077]
    position: [0.355, -0.3235, 0.1385]
    yaw: 1.178
    on: table
    mass: 0.07
    color: [0.2, 0.45, 0.85, 1]
    features: [light]
  - name: obj35
    shape: cylinder
    radius: 0.018
    height: 0.113
    position: [0.4675, -0.093, 0.1565]
    yaw: -2.731
    on: table
    mass: 0.135
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj36
    shape: cylinder
    radius: 0.0155
    height: 0.112
    position: [0.405, -0.311, 0.156]
    yaw: 0.72
    on: table
    mass: 0.15
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj37
    shape: box
    size: [0.036, 0.036, 0.076]
    position: [0.4865, -0.336, 0.138]
    yaw: -1.737
    on: table
    mass: 0.135
    color: [0.2, 0.7, 0.75, 1]
  - name: obj38
    shape: box
    size: [0.035, 0.027, 0.113]
    position: [0.497, 0.2075, 0.1565]
    yaw: -1.463
    on: table
    mass: 0.08
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj39
    shape: box
    size: [0.028, 0.039, 0.066]
    position: [0.362, 0.3205, 0.133]
    yaw: 0.488
    on: table
    mass: 0.115
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj40
    shape: box
    size: [0.03, 0.041, 0.092]
    position: [0.3565, -0.1585, 0.146]
    yaw: 0.113
    on: table
    mass: 0.175
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
