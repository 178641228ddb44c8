name: clutter_40_s8_v15
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 40 objects, side grasps only; seed 8, variant 15."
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
    height: 0.096
    position: [0.385, 0.007, 0.148]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0165
    height: 0.085
    position: [0.454, 0.0375, 0.1425]
    yaw: 0.416
    on: table
    mass: 0.055
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj02
    shape: cylinder
    radius: 0.018
    height: 0.115
    position: [0.4045, 0.082, 0.1575]
    yaw: 1.314
    on: table
    mass: 0.105
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj03
    shape: box
    size: [0.03, 0.035, 0.091]
    position: [0.3405, 0.0665, 0.1455]
    yaw: 2.212
    on: table
    mass: 0.165
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj04
    shape: box
    size: [0.034, 0.033, 0.119]
    position: [0.311, 0.0095, 0.1595]
    yaw: 3.109
    on: table
    mass: 0.165
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj05
    shape: cylinder
    radius: 0.014
    height: 0.098
    position: [0.3395, -0.046, 0.149]
    yaw: -2.276185307
    on: table
    mass: 0.16
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj06
    shape: cylinder
    radius: 0.018
    height: 0.093
    position: [0.399, -0.066, 0.1465]
    yaw: -1.379185307
    on: table
    mass: 0.2
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj07
    shape: cylinder
    radius: 0.0165
    height: 0.096
    position: [0.4525, -0.028, 0.148]
    yaw: -0.4811853072
    on: table
    mass: 0.12
    color: [0.2, 0.45, 0.85, 1]
  - name: obj08
    shape: box
    size: [0.029, 0.031, 0.064]
    position: [0.465, 0.441, 0.132]
    yaw: 1.531
    on: table
    mass: 0.11
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj09
    shape: cylinder
    radius: 0.016
    height: 0.063
    position: [0.4595, -0.425, 0.1315]
    yaw: 1.479
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj10
    shape: box
    size: [0.031, 0.037, 0.068]
    position: [0.515, 0.436, 0.134]
    yaw: -1.763
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj11
    shape: cylinder
    radius: 0.0165
    height: 0.078
    position: [0.5085, -0.429, 0.139]
    yaw: 1.81
    on: table
    mass: 0.195
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj12
    shape: cylinder
    radius: 0.0155
    height: 0.07
    position: [0.4155, 0.456, 0.135]
    yaw: 3.14
    on: table
    mass: 0.055
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj13
    shape: box
    size: [0.026, 0.042, 0.062]
    position: [0.428, -0.451, 0.131]
    yaw: -2.249
    on: table
    mass: 0.155
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj14
    shape: cylinder
    radius: 0.018
    height: 0.08
    position: [0.469, -0.2135, 0.14]
    yaw: -0.317
    on: table
    mass: 0.18
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj15
    shape: cylinder
    radius: 0.015
    height: 0.077
    position: [0.439, 0.205, 0.1385]
    yaw: -2.155
    on: table
    mass: 0.1
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj16
    shape: cylinder
    radius: 0.0195
    height: 0.117
    position: [0.485, -0.1375, 0.1585]
    yaw: 0.295
    on: table
    mass: 0.19
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj17
    shape: cylinder
    radius: 0.013
    height: 0.102
    position: [0.4855, -0.294, 0.151]
    yaw: -2.928
    on: table
    mass: 0.13
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj18
    shape: box
    size: [0.031, 0.034, 0.12]
    position: [0.363, -0.143, 0.16]
    yaw: -0.232
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj19
    shape: cylinder
    radius: 0.016
    height: 0.083
    position: [0.451, -0.261, 0.1415]
    yaw: 1.428
    on: table
    mass: 0.175
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj20
    shape: cylinder
    radius: 0.0195
    height: 0.087
    position: [0.349, 0.201, 0.1435]
    yaw: -1.678
    on: table
    mass: 0.08
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj21
    shape: box
    size: [0.038, 0.03, 0.107]
    position: [0.459, 0.113, 0.1535]
    yaw: 0.068
    on: table
    mass: 0.09
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj22
    shape: box
    size: [0.028, 0.037, 0.11]
    position: [0.416, -0.1305, 0.155]
    yaw: 2.037
    on: table
    mass: 0.15
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj23
    shape: box
    size: [0.031, 0.034, 0.062]
    position: [0.425, 0.302, 0.131]
    yaw: 1.589
    on: table
    mass: 0.17
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj24
    shape: box
    size: [0.041, 0.026, 0.098]
    position: [0.3515, -0.335, 0.149]
    yaw: 1.344
    on: table
    mass: 0.18
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj25
    shape: cylinder
    radius: 0.0175
    height: 0.117
    position: [0.315, 0.3295, 0.1585]
    yaw: -1.173
    on: table
    mass: 0.12
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj26
    shape: box
    size: [0.042, 0.025, 0.075]
    position: [0.2905, -0.223, 0.1375]
    yaw: -0.43
    on: table
    mass: 0.2
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj27
    shape: cylinder
    radius: 0.0195
    height: 0.07
    position: [0.3065, -0.308, 0.135]
    yaw: -1.347
    on: table
    mass: 0.2
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj28
    shape: cylinder
    radius: 0.017
    height: 0.083
    position: [0.4415, -0.3085, 0.1415]
    yaw: -0.514
    on: table
    mass: 0.135
    color: [0.2, 0.7, 0.75, 1]
  - name: obj29
    shape: box
    size: [0.03, 0.034, 0.083]
    position: [0.3885, 0.1295, 0.1415]
    yaw: 3.099
    on: table
    mass: 0.145
    color: [0.2, 0.45, 0.85, 1]
  - name: obj30
    shape: box
    size: [0.025, 0.026, 0.079]
    position: [0.3285, -0.18, 0.1395]
    yaw: 1.469
    on: table
    mass: 0.075
    color: [0.9, 0.55, 0.2, 1]
    features: [small, light]
  - name: obj31
    shape: cylinder
    radius: 0.014
    height: 0.119
    position: [0.4065, 0.247, 0.1595]
    yaw: 1.37
    on: table
    mass: 0.075
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj32
    shape: cylinder
    radius: 0.0165
    height: 0.07
    position: [0.3965, -0.2125, 0.135]
    yaw: 0.496
    on: table
    mass: 0.11
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj33
    shape: box
    size: [0.03, 0.03, 0.111]
    position: [0.244, -0.289, 0.1555]
    yaw: -3.055
    on: table
    mass: 0.07
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj34
    shape: cylinder
    radius: 0.0175
    height: 0.118
    position: [0.2975, 0.278, 0.159]
    yaw: -2.447
    on: table
    mass: 0.195
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj35
    shape: box
    size: [0.029, 0.041, 0.116]
    position: [0.381, -0.2665, 0.158]
    yaw: 1.186
    on: table
    mass: 0.055
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj36
    shape: cylinder
    radius: 0.0205
    height: 0.11
    position: [0.397, -0.333, 0.155]
    yaw: 0.054
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj37
    shape: box
    size: [0.027, 0.028, 0.118]
    position: [0.499, -0.0305, 0.159]
    yaw: -2.355
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj38
    shape: cylinder
    radius: 0.0195
    height: 0.071
    position: [0.4885, 0.269, 0.1355]
    yaw: 1.652
    on: table
    mass: 0.1
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj39
    shape: box
    size: [0.028, 0.042, 0.102]
    position: [0.3465, 0.2525, 0.151]
    yaw: 1.114
    on: table
    mass: 0.05
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj40
    shape: box
    size: [0.034, 0.032, 0.091]
    position: [0.475, 0.1565, 0.1455]
    yaw: -0.167
    on: table
    mass: 0.155
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
goal:
  - (holding ?arm red)
