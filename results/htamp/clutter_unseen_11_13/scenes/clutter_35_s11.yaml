name: clutter_35_s11_v8
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 11, variant 8."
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
    radius: 0.018
    height: 0.098
    position: [0.4, -0.028, 0.149]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.03, 0.03, 0.104]
    position: [0.4655, 0, 0.152]
    yaw: 0.4
    on: table
    mass: 0.195
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj02
    shape: cylinder
    radius: 0.0125
    height: 0.116
    position: [0.4205, 0.0445, 0.158]
    yaw: 1.298
    on: table
    mass: 0.085
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj03
    shape: cylinder
    radius: 0.017
    height: 0.087
    position: [0.3535, 0.037, 0.1435]
    yaw: 2.195
    on: table
    mass: 0.075
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj04
    shape: cylinder
    radius: 0.015
    height: 0.104
    position: [0.3225, -0.024, 0.152]
    yaw: 3.093
    on: table
    mass: 0.15
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj05
    shape: box
    size: [0.034, 0.031, 0.107]
    position: [0.349, -0.086, 0.1535]
    yaw: -2.293185307
    on: table
    mass: 0.09
    color: [0.9, 0.55, 0.2, 1]
  - name: obj06
    shape: cylinder
    radius: 0.013
    height: 0.115
    position: [0.413, -0.1005, 0.1575]
    yaw: -1.395185307
    on: table
    mass: 0.175
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj07
    shape: box
    size: [0.03, 0.036, 0.086]
    position: [0.464, -0.063, 0.143]
    yaw: -0.4971853072
    on: table
    mass: 0.105
    color: [0.55, 0.35, 0.75, 1]
  - name: obj08
    shape: cylinder
    radius: 0.017
    height: 0.07
    position: [0.434, 0.4385, 0.135]
    yaw: 2.376
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj09
    shape: box
    size: [0.033, 0.042, 0.077]
    position: [0.51, -0.4355, 0.1385]
    yaw: -0.495
    on: table
    mass: 0.115
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj10
    shape: cylinder
    radius: 0.0125
    height: 0.079
    position: [0.491, 0.419, 0.1395]
    yaw: 0.838
    on: table
    mass: 0.185
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj11
    shape: box
    size: [0.037, 0.026, 0.073]
    position: [0.4395, -0.4295, 0.1365]
    yaw: -2.7
    on: table
    mass: 0.15
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj12
    shape: cylinder
    radius: 0.0165
    height: 0.077
    position: [0.5225, 0.4575, 0.1385]
    yaw: 1.74
    on: table
    mass: 0.2
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj13
    shape: cylinder
    radius: 0.0135
    height: 0.076
    position: [0.4785, -0.409, 0.138]
    yaw: 2.986
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj14
    shape: cylinder
    radius: 0.0155
    height: 0.103
    position: [0.401, 0.1675, 0.1515]
    yaw: 0.872
    on: table
    mass: 0.14
    color: [0.15, 0.65, 0.3, 1]
  - name: obj15
    shape: cylinder
    radius: 0.015
    height: 0.108
    position: [0.4985, 0.143, 0.154]
    yaw: -2.366
    on: table
    mass: 0.16
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj16
    shape: cylinder
    radius: 0.015
    height: 0.118
    position: [0.4625, -0.2725, 0.159]
    yaw: -1.394
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj17
    shape: box
    size: [0.034, 0.03, 0.086]
    position: [0.281, -0.274, 0.143]
    yaw: 1.02
    on: table
    mass: 0.17
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj18
    shape: box
    size: [0.032, 0.04, 0.066]
    position: [0.3935, -0.197, 0.133]
    yaw: -0.31
    on: table
    mass: 0.165
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj19
    shape: cylinder
    radius: 0.0155
    height: 0.079
    position: [0.423, 0.099, 0.1395]
    yaw: -1.575
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj20
    shape: box
    size: [0.036, 0.04, 0.113]
    position: [0.483, -0.324, 0.1565]
    yaw: -1.988
    on: table
    mass: 0.115
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj21
    shape: cylinder
    radius: 0.019
    height: 0.081
    position: [0.358, -0.3065, 0.1405]
    yaw: 2.886
    on: table
    mass: 0.085
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj22
    shape: box
    size: [0.041, 0.04, 0.061]
    position: [0.4495, 0.2615, 0.1305]
    yaw: 0.351
    on: table
    mass: 0.11
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj23
    shape: cylinder
    radius: 0.0125
    height: 0.118
    position: [0.432, -0.2325, 0.159]
    yaw: 3.079
    on: table
    mass: 0.195
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj24
    shape: box
    size: [0.033, 0.032, 0.08]
    position: [0.4765, 0.087, 0.14]
    yaw: 0.337
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj25
    shape: cylinder
    radius: 0.0135
    height: 0.114
    position: [0.438, 0.1845, 0.157]
    yaw: -1.434
    on: table
    mass: 0.1
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj26
    shape: cylinder
    radius: 0.021
    height: 0.075
    position: [0.3805, 0.267, 0.1375]
    yaw: 0.903
    on: table
    mass: 0.075
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj27
    shape: cylinder
    radius: 0.021
    height: 0.104
    position: [0.4615, -0.142, 0.152]
    yaw: -1.048
    on: table
    mass: 0.06
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj28
    shape: cylinder
    radius: 0.015
    height: 0.086
    position: [0.4295, -0.31, 0.143]
    yaw: 0.024
    on: table
    mass: 0.19
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj29
    shape: cylinder
    radius: 0.0185
    height: 0.098
    position: [0.3, 0.327, 0.149]
    yaw: 2.263
    on: table
    mass: 0.11
    color: [0.2, 0.45, 0.85, 1]
  - name: obj30
    shape: cylinder
    radius: 0.02
    height: 0.073
    position: [0.4395, 0.327, 0.1365]
    yaw: 2.435
    on: table
    mass: 0.165
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj31
    shape: box
    size: [0.036, 0.034, 0.068]
    position: [0.3405, 0.2145, 0.134]
    yaw: 1.232
    on: table
    mass: 0.095
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj32
    shape: cylinder
    radius: 0.0205
    height: 0.104
    position: [0.2715, 0.278, 0.152]
    yaw: -0.496
    on: table
    mass: 0.07
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj33
    shape: box
    size: [0.026, 0.033, 0.093]
    position: [0.494, 0.2895, 0.1465]
    yaw: 3.113
    on: table
    mass: 0.115
    color: [0.2, 0.7, 0.75, 1]
  - name: obj34
    shape: cylinder
    radius: 0.0185
    height: 0.07
    position: [0.4985, -0.2185, 0.135]
    yaw: 0.845
    on: table
    mass: 0.09
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj35
    shape: cylinder
    radius: 0.016
    height: 0.061
    position: [0.459, -0.1965, 0.1305]
    yaw: -1.558
    on: table
    mass: 0.15
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
goal:
  - (holding ?arm red)
