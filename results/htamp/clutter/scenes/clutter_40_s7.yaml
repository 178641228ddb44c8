name: clutter_40_s7_v11
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 40 objects, side grasps only; seed 7, variant 11."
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
    position: [0.388, -0.025, 0.149]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.03, 0.034, 0.097]
    position: [0.459, -0.007, 0.1485]
    yaw: 0.249
    on: table
    mass: 0.125
    color: [0.55, 0.35, 0.75, 1]
  - name: obj02
    shape: box
    size: [0.036, 0.034, 0.113]
    position: [0.4175, 0.041, 0.1565]
    yaw: 1.146
    on: table
    mass: 0.05
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj03
    shape: cylinder
    radius: 0.0145
    height: 0.105
    position: [0.3575, 0.034, 0.1525]
    yaw: 2.044
    on: table
    mass: 0.08
    color: [0.9, 0.55, 0.2, 1]
    features: [small, light]
  - name: obj04
    shape: cylinder
    radius: 0.014
    height: 0.103
    position: [0.3175, -0.0105, 0.1515]
    yaw: 2.941
    on: table
    mass: 0.17
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj05
    shape: box
    size: [0.035, 0.029, 0.106]
    position: [0.3305, -0.073, 0.153]
    yaw: -2.444185307
    on: table
    mass: 0.075
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj06
    shape: box
    size: [0.03, 0.033, 0.087]
    position: [0.39, -0.099, 0.1435]
    yaw: -1.546185307
    on: table
    mass: 0.175
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj07
    shape: box
    size: [0.026, 0.034, 0.117]
    position: [0.4425, -0.0665, 0.1585]
    yaw: -0.6491853072
    on: table
    mass: 0.07
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj08
    shape: cylinder
    radius: 0.015
    height: 0.063
    position: [0.473, 0.428, 0.1315]
    yaw: -0.659
    on: table
    mass: 0.05
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj09
    shape: box
    size: [0.034, 0.031, 0.068]
    position: [0.506, -0.4255, 0.134]
    yaw: -2.306
    on: table
    mass: 0.175
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj10
    shape: box
    size: [0.027, 0.033, 0.071]
    position: [0.4205, 0.428, 0.1355]
    yaw: 2.901
    on: table
    mass: 0.125
    color: [0.9, 0.55, 0.2, 1]
  - name: obj11
    shape: box
    size: [0.04, 0.028, 0.073]
    position: [0.429, -0.4325, 0.1365]
    yaw: 0.748
    on: table
    mass: 0.055
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj12
    shape: cylinder
    radius: 0.0155
    height: 0.07
    position: [0.518, 0.4245, 0.135]
    yaw: -2.202
    on: table
    mass: 0.165
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj13
    shape: cylinder
    radius: 0.015
    height: 0.066
    position: [0.472, -0.455, 0.133]
    yaw: -1.953
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj14
    shape: box
    size: [0.037, 0.04, 0.105]
    position: [0.2925, -0.269, 0.1525]
    yaw: 0.767
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj15
    shape: box
    size: [0.041, 0.042, 0.094]
    position: [0.41, -0.3145, 0.147]
    yaw: 2.689
    on: table
    mass: 0.125
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj16
    shape: cylinder
    radius: 0.0145
    height: 0.108
    position: [0.3515, 0.206, 0.154]
    yaw: 1.376
    on: table
    mass: 0.18
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj17
    shape: cylinder
    radius: 0.0185
    height: 0.101
    position: [0.2525, 0.3145, 0.1505]
    yaw: -1.499
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj18
    shape: box
    size: [0.04, 0.037, 0.113]
    position: [0.345, 0.304, 0.1565]
    yaw: -2.295
    on: table
    mass: 0.125
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj19
    shape: box
    size: [0.042, 0.033, 0.083]
    position: [0.4325, -0.1945, 0.1415]
    yaw: -0.452
    on: table
    mass: 0.13
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj20
    shape: box
    size: [0.04, 0.041, 0.087]
    position: [0.3735, -0.1735, 0.1435]
    yaw: -1.776
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj21
    shape: cylinder
    radius: 0.016
    height: 0.114
    position: [0.492, -0.1285, 0.157]
    yaw: -2.172
    on: table
    mass: 0.14
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj22
    shape: box
    size: [0.034, 0.028, 0.069]
    position: [0.497, -0.076, 0.1345]
    yaw: 0.483
    on: table
    mass: 0.15
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj23
    shape: box
    size: [0.037, 0.034, 0.116]
    position: [0.421, -0.256, 0.158]
    yaw: -1.439
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj24
    shape: cylinder
    radius: 0.0175
    height: 0.074
    position: [0.3665, -0.236, 0.137]
    yaw: -1.855
    on: table
    mass: 0.115
    color: [0.55, 0.35, 0.75, 1]
  - name: obj25
    shape: cylinder
    radius: 0.0185
    height: 0.092
    position: [0.4155, 0.2415, 0.146]
    yaw: -0.805
    on: table
    mass: 0.115
    color: [0.2, 0.45, 0.85, 1]
  - name: obj26
    shape: box
    size: [0.032, 0.04, 0.104]
    position: [0.4885, 0.3, 0.152]
    yaw: -1.513
    on: table
    mass: 0.145
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj27
    shape: box
    size: [0.037, 0.04, 0.105]
    position: [0.483, 0.133, 0.1525]
    yaw: -2.046
    on: table
    mass: 0.12
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj28
    shape: box
    size: [0.032, 0.041, 0.097]
    position: [0.2485, -0.331, 0.1485]
    yaw: -0.645
    on: table
    mass: 0.115
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj29
    shape: box
    size: [0.041, 0.029, 0.085]
    position: [0.392, 0.337, 0.1425]
    yaw: -0.087
    on: table
    mass: 0.05
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj30
    shape: cylinder
    radius: 0.021
    height: 0.078
    position: [0.324, -0.3235, 0.139]
    yaw: 0.402
    on: table
    mass: 0.19
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj31
    shape: cylinder
    radius: 0.014
    height: 0.098
    position: [0.2655, -0.22, 0.149]
    yaw: 0.95
    on: table
    mass: 0.12
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj32
    shape: cylinder
    radius: 0.0145
    height: 0.094
    position: [0.458, 0.26, 0.147]
    yaw: -2.199
    on: table
    mass: 0.075
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj33
    shape: box
    size: [0.033, 0.036, 0.093]
    position: [0.4755, -0.289, 0.1465]
    yaw: -1.695
    on: table
    mass: 0.18
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj34
    shape: box
    size: [0.026, 0.035, 0.074]
    position: [0.303, -0.211, 0.137]
    yaw: 0.219
    on: table
    mass: 0.2
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj35
    shape: cylinder
    radius: 0.02
    height: 0.077
    position: [0.42, 0.111, 0.1385]
    yaw: -2.08
    on: table
    mass: 0.055
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj36
    shape: box
    size: [0.027, 0.031, 0.078]
    position: [0.4815, 0.187, 0.139]
    yaw: 0.106
    on: table
    mass: 0.05
    color: [0.2, 0.45, 0.85, 1]
    features: [light]
  - name: obj37
    shape: cylinder
    radius: 0.014
    height: 0.105
    position: [0.4875, 0.0495, 0.1525]
    yaw: 0.715
    on: table
    mass: 0.13
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj38
    shape: box
    size: [0.026, 0.028, 0.097]
    position: [0.4705, -0.3385, 0.1485]
    yaw: 2.926
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj39
    shape: box
    size: [0.034, 0.037, 0.1]
    position: [0.394, 0.1665, 0.15]
    yaw: -0.212
    on: table
    mass: 0.15
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj40
    shape: box
    size: [0.041, 0.032, 0.113]
    position: [0.4865, -0.1945, 0.1565]
    yaw: -1.533
    on: table
    mass: 0.055
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
goal:
  - (holding ?arm red)
