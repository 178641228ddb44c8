name: clutter_35_s17_v13
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 17, variant 13."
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
    height: 0.105
    position: [0.385, 0.022, 0.1525]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0165
    height: 0.113
    position: [0.4495, 0.039, 0.1565]
    yaw: 0.254
    on: table
    mass: 0.085
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj02
    shape: cylinder
    radius: 0.0165
    height: 0.086
    position: [0.414, 0.0875, 0.143]
    yaw: 1.152
    on: table
    mass: 0.065
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj03
    shape: box
    size: [0.031, 0.029, 0.094]
    position: [0.353, 0.084, 0.147]
    yaw: 2.049
    on: table
    mass: 0.11
    color: [0.2, 0.45, 0.85, 1]
  - name: obj04
    shape: cylinder
    radius: 0.0175
    height: 0.094
    position: [0.3145, 0.036, 0.147]
    yaw: 2.947
    on: table
    mass: 0.07
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj05
    shape: box
    size: [0.03, 0.032, 0.105]
    position: [0.3325, -0.0225, 0.1525]
    yaw: -2.438185307
    on: table
    mass: 0.175
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj06
    shape: box
    size: [0.036, 0.026, 0.095]
    position: [0.387, -0.0455, 0.1475]
    yaw: -1.541185307
    on: table
    mass: 0.17
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj07
    shape: cylinder
    radius: 0.016
    height: 0.095
    position: [0.437, -0.017, 0.1475]
    yaw: -0.6431853072
    on: table
    mass: 0.2
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj08
    shape: cylinder
    radius: 0.0195
    height: 0.063
    position: [0.4835, 0.455, 0.1315]
    yaw: -1.569
    on: table
    mass: 0.05
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj09
    shape: cylinder
    radius: 0.015
    height: 0.062
    position: [0.513, -0.433, 0.131]
    yaw: 0.298
    on: table
    mass: 0.15
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.021
    height: 0.061
    position: [0.424, 0.4245, 0.1305]
    yaw: 2.771
    on: table
    mass: 0.115
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj11
    shape: box
    size: [0.026, 0.028, 0.074]
    position: [0.4645, -0.433, 0.137]
    yaw: -2.363
    on: table
    mass: 0.055
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj12
    shape: box
    size: [0.04, 0.03, 0.072]
    position: [0.515, 0.422, 0.136]
    yaw: -2.461
    on: table
    mass: 0.11
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj13
    shape: box
    size: [0.028, 0.033, 0.061]
    position: [0.422, -0.451, 0.1305]
    yaw: 0.075
    on: table
    mass: 0.1
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj14
    shape: box
    size: [0.041, 0.034, 0.111]
    position: [0.324, -0.2195, 0.1555]
    yaw: 0.685
    on: table
    mass: 0.165
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj15
    shape: cylinder
    radius: 0.013
    height: 0.073
    position: [0.4625, 0.1215, 0.1365]
    yaw: 2.333
    on: table
    mass: 0.13
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj16
    shape: box
    size: [0.042, 0.027, 0.098]
    position: [0.4555, -0.244, 0.149]
    yaw: 2.118
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj17
    shape: cylinder
    radius: 0.0195
    height: 0.09
    position: [0.414, -0.1195, 0.145]
    yaw: 1.151
    on: table
    mass: 0.09
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj18
    shape: cylinder
    radius: 0.0165
    height: 0.089
    position: [0.4865, 0.2425, 0.1445]
    yaw: -3.103
    on: table
    mass: 0.155
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj19
    shape: box
    size: [0.034, 0.026, 0.083]
    position: [0.47, -0.3215, 0.1415]
    yaw: -2.743
    on: table
    mass: 0.2
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj20
    shape: cylinder
    radius: 0.02
    height: 0.087
    position: [0.3225, 0.3075, 0.1435]
    yaw: -2.717
    on: table
    mass: 0.16
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj21
    shape: box
    size: [0.036, 0.031, 0.106]
    position: [0.427, -0.185, 0.153]
    yaw: -2.769
    on: table
    mass: 0.175
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj22
    shape: cylinder
    radius: 0.0185
    height: 0.12
    position: [0.2535, -0.2085, 0.16]
    yaw: 1.667
    on: table
    mass: 0.16
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj23
    shape: box
    size: [0.035, 0.034, 0.064]
    position: [0.404, 0.3195, 0.132]
    yaw: -1.087
    on: table
    mass: 0.12
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj24
    shape: box
    size: [0.038, 0.029, 0.093]
    position: [0.3835, 0.2245, 0.1465]
    yaw: -0.04
    on: table
    mass: 0.115
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj25
    shape: cylinder
    radius: 0.014
    height: 0.104
    position: [0.4345, -0.2825, 0.152]
    yaw: -1.824
    on: table
    mass: 0.075
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj26
    shape: box
    size: [0.027, 0.03, 0.086]
    position: [0.2885, -0.294, 0.143]
    yaw: -1.263
    on: table
    mass: 0.145
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj27
    shape: box
    size: [0.032, 0.033, 0.062]
    position: [0.482, -0.1085, 0.131]
    yaw: -2.351
    on: table
    mass: 0.055
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj28
    shape: cylinder
    radius: 0.019
    height: 0.07
    position: [0.294, -0.1665, 0.135]
    yaw: -3.074
    on: table
    mass: 0.195
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj29
    shape: cylinder
    radius: 0.0145
    height: 0.085
    position: [0.333, -0.1195, 0.1425]
    yaw: 1.281
    on: table
    mass: 0.06
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj30
    shape: box
    size: [0.039, 0.028, 0.09]
    position: [0.4715, 0.082, 0.145]
    yaw: -0.112
    on: table
    mass: 0.07
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj31
    shape: box
    size: [0.041, 0.038, 0.061]
    position: [0.483, 0.178, 0.1305]
    yaw: -2.946
    on: table
    mass: 0.055
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj32
    shape: box
    size: [0.036, 0.025, 0.08]
    position: [0.395, -0.272, 0.14]
    yaw: -1.43
    on: table
    mass: 0.175
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj33
    shape: box
    size: [0.04, 0.034, 0.087]
    position: [0.4755, 0.315, 0.1435]
    yaw: -1.653
    on: table
    mass: 0.155
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj34
    shape: cylinder
    radius: 0.0135
    height: 0.112
    position: [0.2345, -0.3085, 0.156]
    yaw: -2.354
    on: table
    mass: 0.09
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj35
    shape: box
    size: [0.04, 0.035, 0.078]
    position: [0.423, 0.263, 0.139]
    yaw: -0.63
    on: table
    mass: 0.18
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
