name: clutter_40_s21_v15
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 40 objects, side grasps only; seed 21, variant 15."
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
    height: 0.103
    position: [0.41, 0.022, 0.1515]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0175
    height: 0.117
    position: [0.47, 0.0635, 0.1585]
    yaw: 0.603
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj02
    shape: box
    size: [0.033, 0.029, 0.103]
    position: [0.415, 0.0965, 0.1515]
    yaw: 1.501
    on: table
    mass: 0.09
    color: [0.2, 0.7, 0.75, 1]
  - name: obj03
    shape: cylinder
    radius: 0.013
    height: 0.09
    position: [0.358, 0.0695, 0.145]
    yaw: 2.398
    on: table
    mass: 0.16
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj04
    shape: box
    size: [0.036, 0.035, 0.105]
    position: [0.334, 0.01, 0.1525]
    yaw: -2.987185307
    on: table
    mass: 0.125
    color: [0.45, 0.3, 0.2, 1]
  - name: obj05
    shape: box
    size: [0.03, 0.032, 0.095]
    position: [0.374, -0.041, 0.1475]
    yaw: -2.089185307
    on: table
    mass: 0.115
    color: [0.2, 0.7, 0.75, 1]
  - name: obj06
    shape: box
    size: [0.031, 0.03, 0.086]
    position: [0.439, -0.051, 0.143]
    yaw: -1.192185307
    on: table
    mass: 0.195
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj07
    shape: box
    size: [0.031, 0.029, 0.11]
    position: [0.478, 0.0015, 0.155]
    yaw: -0.2941853072
    on: table
    mass: 0.05
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj08
    shape: box
    size: [0.028, 0.035, 0.069]
    position: [0.446, 0.4545, 0.1345]
    yaw: -0.23
    on: table
    mass: 0.1
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj09
    shape: box
    size: [0.034, 0.034, 0.074]
    position: [0.5145, -0.4415, 0.137]
    yaw: -0.252
    on: table
    mass: 0.175
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj10
    shape: cylinder
    radius: 0.016
    height: 0.077
    position: [0.4955, 0.452, 0.1385]
    yaw: 2.33
    on: table
    mass: 0.09
    color: [0.2, 0.7, 0.75, 1]
  - name: obj11
    shape: box
    size: [0.035, 0.034, 0.08]
    position: [0.434, -0.4355, 0.14]
    yaw: 2.019
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj12
    shape: cylinder
    radius: 0.0185
    height: 0.074
    position: [0.519, 0.4135, 0.137]
    yaw: -1.776
    on: table
    mass: 0.185
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj13
    shape: box
    size: [0.032, 0.025, 0.063]
    position: [0.472, -0.4145, 0.1315]
    yaw: 1.879
    on: table
    mass: 0.05
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj14
    shape: box
    size: [0.036, 0.027, 0.095]
    position: [0.4475, -0.17, 0.1475]
    yaw: -1.198
    on: table
    mass: 0.17
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj15
    shape: cylinder
    radius: 0.0145
    height: 0.068
    position: [0.372, 0.2455, 0.134]
    yaw: 0.257
    on: table
    mass: 0.195
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj16
    shape: box
    size: [0.026, 0.026, 0.095]
    position: [0.396, 0.329, 0.1475]
    yaw: -0.621
    on: table
    mass: 0.175
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj17
    shape: cylinder
    radius: 0.02
    height: 0.076
    position: [0.446, 0.1905, 0.138]
    yaw: 3.13
    on: table
    mass: 0.17
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj18
    shape: box
    size: [0.03, 0.034, 0.117]
    position: [0.3885, -0.1805, 0.1585]
    yaw: -2.516
    on: table
    mass: 0.16
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj19
    shape: box
    size: [0.033, 0.041, 0.064]
    position: [0.315, 0.29, 0.132]
    yaw: -0.73
    on: table
    mass: 0.13
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj20
    shape: cylinder
    radius: 0.015
    height: 0.092
    position: [0.3425, -0.3375, 0.146]
    yaw: -0.527
    on: table
    mass: 0.135
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj21
    shape: box
    size: [0.036, 0.038, 0.101]
    position: [0.4445, -0.325, 0.1505]
    yaw: 0.131
    on: table
    mass: 0.15
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj22
    shape: cylinder
    radius: 0.016
    height: 0.077
    position: [0.2635, 0.2505, 0.1385]
    yaw: 1.578
    on: table
    mass: 0.175
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj23
    shape: box
    size: [0.036, 0.033, 0.073]
    position: [0.2615, -0.2705, 0.1365]
    yaw: 0.468
    on: table
    mass: 0.06
    color: [0.6, 0.6, 0.6, 1]
    features: [light]
  - name: obj24
    shape: cylinder
    radius: 0.016
    height: 0.096
    position: [0.5015, 0.2055, 0.148]
    yaw: 0.714
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj25
    shape: box
    size: [0.038, 0.025, 0.087]
    position: [0.43, -0.1145, 0.1435]
    yaw: -2.842
    on: table
    mass: 0.1
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj26
    shape: cylinder
    radius: 0.0165
    height: 0.062
    position: [0.4975, 0.2795, 0.131]
    yaw: 1.285
    on: table
    mass: 0.135
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj27
    shape: cylinder
    radius: 0.0195
    height: 0.073
    position: [0.352, -0.2645, 0.1365]
    yaw: 0.74
    on: table
    mass: 0.13
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj28
    shape: box
    size: [0.035, 0.027, 0.081]
    position: [0.466, 0.315, 0.1405]
    yaw: 0.932
    on: table
    mass: 0.165
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj29
    shape: box
    size: [0.026, 0.034, 0.067]
    position: [0.489, -0.0865, 0.1335]
    yaw: -1.536
    on: table
    mass: 0.11
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj30
    shape: box
    size: [0.029, 0.037, 0.074]
    position: [0.272, -0.328, 0.137]
    yaw: 1.299
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj31
    shape: box
    size: [0.027, 0.031, 0.072]
    position: [0.4925, -0.2135, 0.136]
    yaw: -2.855
    on: table
    mass: 0.19
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj32
    shape: box
    size: [0.04, 0.03, 0.089]
    position: [0.4815, 0.1285, 0.1445]
    yaw: 1.233
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj33
    shape: cylinder
    radius: 0.016
    height: 0.074
    position: [0.497, -0.1535, 0.137]
    yaw: 2.618
    on: table
    mass: 0.165
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj34
    shape: box
    size: [0.036, 0.036, 0.074]
    position: [0.426, -0.2485, 0.137]
    yaw: 2.693
    on: table
    mass: 0.085
    color: [0.6, 0.6, 0.6, 1]
  - name: obj35
    shape: cylinder
    radius: 0.0145
    height: 0.095
    position: [0.4785, 0.243, 0.1475]
    yaw: 0.629
    on: table
    mass: 0.2
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj36
    shape: box
    size: [0.034, 0.039, 0.094]
    position: [0.4275, 0.281, 0.147]
    yaw: 1.206
    on: table
    mass: 0.14
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj37
    shape: cylinder
    radius: 0.0165
    height: 0.113
    position: [0.313, -0.299, 0.1565]
    yaw: -1.447
    on: table
    mass: 0.065
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj38
    shape: cylinder
    radius: 0.017
    height: 0.07
    position: [0.383, -0.324, 0.135]
    yaw: 0.773
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj39
    shape: cylinder
    radius: 0.014
    height: 0.097
    position: [0.4125, 0.1405, 0.1485]
    yaw: 2.221
    on: table
    mass: 0.17
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj40
    shape: cylinder
    radius: 0.015
    height: 0.063
    position: [0.3575, 0.3425, 0.1315]
    yaw: 1.204
    on: table
    mass: 0.115
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
goal:
  - (holding ?arm red)
