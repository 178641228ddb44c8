name: clutter_40_s14_v14
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 40 objects, side grasps only; seed 14, variant 14."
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
    height: 0.099
    position: [0.392, -0.024, 0.1495]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.036, 0.035, 0.119]
    position: [0.4685, -0.0185, 0.1595]
    yaw: 0.072
    on: table
    mass: 0.19
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj02
    shape: cylinder
    radius: 0.013
    height: 0.107
    position: [0.4335, 0.0365, 0.1535]
    yaw: 0.969
    on: table
    mass: 0.09
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj03
    shape: cylinder
    radius: 0.016
    height: 0.107
    position: [0.3695, 0.0495, 0.1535]
    yaw: 1.867
    on: table
    mass: 0.165
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj04
    shape: cylinder
    radius: 0.0145
    height: 0.109
    position: [0.321, 0.004, 0.1545]
    yaw: 2.765
    on: table
    mass: 0.08
    color: [0.9, 0.55, 0.2, 1]
    features: [small, light]
  - name: obj05
    shape: cylinder
    radius: 0.0155
    height: 0.117
    position: [0.325, -0.0625, 0.1585]
    yaw: -2.621185307
    on: table
    mass: 0.115
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj06
    shape: box
    size: [0.029, 0.027, 0.097]
    position: [0.3805, -0.097, 0.1485]
    yaw: -1.723185307
    on: table
    mass: 0.195
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj07
    shape: box
    size: [0.035, 0.035, 0.11]
    position: [0.445, -0.0815, 0.155]
    yaw: -0.8261853072
    on: table
    mass: 0.12
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj08
    shape: cylinder
    radius: 0.014
    height: 0.079
    position: [0.434, 0.417, 0.1395]
    yaw: -0.756
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj09
    shape: box
    size: [0.041, 0.028, 0.07]
    position: [0.4365, -0.43, 0.135]
    yaw: -2.34
    on: table
    mass: 0.195
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.0205
    height: 0.072
    position: [0.4735, 0.4385, 0.136]
    yaw: -1.159
    on: table
    mass: 0.06
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj11
    shape: cylinder
    radius: 0.0135
    height: 0.079
    position: [0.489, -0.4595, 0.1395]
    yaw: 2.03
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj12
    shape: box
    size: [0.036, 0.033, 0.078]
    position: [0.5215, 0.4365, 0.139]
    yaw: -1.644
    on: table
    mass: 0.195
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj13
    shape: box
    size: [0.031, 0.033, 0.063]
    position: [0.5205, -0.423, 0.1315]
    yaw: -3.125
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj14
    shape: cylinder
    radius: 0.0145
    height: 0.081
    position: [0.3985, -0.302, 0.1405]
    yaw: -2.101
    on: table
    mass: 0.17
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj15
    shape: cylinder
    radius: 0.0155
    height: 0.111
    position: [0.498, -0.1345, 0.1555]
    yaw: -2.755
    on: table
    mass: 0.11
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj16
    shape: box
    size: [0.039, 0.03, 0.086]
    position: [0.3865, 0.3065, 0.143]
    yaw: 2.746
    on: table
    mass: 0.085
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj17
    shape: cylinder
    radius: 0.016
    height: 0.087
    position: [0.38, -0.239, 0.1435]
    yaw: 2.866
    on: table
    mass: 0.13
    color: [0.55, 0.35, 0.75, 1]
  - name: obj18
    shape: box
    size: [0.027, 0.034, 0.067]
    position: [0.474, 0.2115, 0.1335]
    yaw: -0.636
    on: table
    mass: 0.19
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj19
    shape: box
    size: [0.034, 0.032, 0.11]
    position: [0.449, -0.258, 0.155]
    yaw: -0.983
    on: table
    mass: 0.075
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj20
    shape: cylinder
    radius: 0.015
    height: 0.078
    position: [0.3635, -0.1805, 0.139]
    yaw: 1.73
    on: table
    mass: 0.05
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj21
    shape: box
    size: [0.026, 0.03, 0.064]
    position: [0.4875, -0.225, 0.132]
    yaw: 1.597
    on: table
    mass: 0.175
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj22
    shape: cylinder
    radius: 0.0195
    height: 0.085
    position: [0.4315, -0.1785, 0.1425]
    yaw: -0.33
    on: table
    mass: 0.155
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj23
    shape: cylinder
    radius: 0.013
    height: 0.072
    position: [0.4275, 0.2075, 0.136]
    yaw: 2.347
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj24
    shape: cylinder
    radius: 0.015
    height: 0.084
    position: [0.2485, 0.2045, 0.142]
    yaw: -1.143
    on: table
    mass: 0.19
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj25
    shape: cylinder
    radius: 0.019
    height: 0.061
    position: [0.4685, -0.3255, 0.1305]
    yaw: -2.022
    on: table
    mass: 0.1
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj26
    shape: cylinder
    radius: 0.015
    height: 0.09
    position: [0.4355, 0.1295, 0.145]
    yaw: 1.708
    on: table
    mass: 0.08
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj27
    shape: box
    size: [0.026, 0.032, 0.102]
    position: [0.3255, 0.3235, 0.151]
    yaw: -2.112
    on: table
    mass: 0.155
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj28
    shape: cylinder
    radius: 0.016
    height: 0.103
    position: [0.3485, -0.325, 0.1515]
    yaw: 2.577
    on: table
    mass: 0.175
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj29
    shape: cylinder
    radius: 0.016
    height: 0.097
    position: [0.255, -0.2135, 0.1485]
    yaw: 0.864
    on: table
    mass: 0.15
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj30
    shape: cylinder
    radius: 0.0135
    height: 0.062
    position: [0.329, -0.2585, 0.131]
    yaw: -2.806
    on: table
    mass: 0.065
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj31
    shape: cylinder
    radius: 0.02
    height: 0.112
    position: [0.4965, 0.334, 0.156]
    yaw: 0.704
    on: table
    mass: 0.11
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj32
    shape: box
    size: [0.026, 0.026, 0.085]
    position: [0.342, -0.139, 0.1425]
    yaw: 1.846
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj33
    shape: box
    size: [0.037, 0.031, 0.06]
    position: [0.4745, 0.1035, 0.13]
    yaw: 2.208
    on: table
    mass: 0.1
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj34
    shape: cylinder
    radius: 0.019
    height: 0.063
    position: [0.4415, 0.2555, 0.1315]
    yaw: -1.096
    on: table
    mass: 0.135
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj35
    shape: cylinder
    radius: 0.0175
    height: 0.103
    position: [0.312, -0.208, 0.1515]
    yaw: -1.351
    on: table
    mass: 0.055
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj36
    shape: box
    size: [0.037, 0.038, 0.082]
    position: [0.445, 0.3115, 0.141]
    yaw: 0.174
    on: table
    mass: 0.065
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj37
    shape: cylinder
    radius: 0.018
    height: 0.063
    position: [0.4995, 0.256, 0.1315]
    yaw: 0.137
    on: table
    mass: 0.115
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj38
    shape: cylinder
    radius: 0.018
    height: 0.103
    position: [0.2665, -0.2965, 0.1515]
    yaw: -2.605
    on: table
    mass: 0.07
    color: [0.6, 0.6, 0.6, 1]
    features: [light]
  - name: obj39
    shape: cylinder
    radius: 0.0195
    height: 0.077
    position: [0.24, 0.126, 0.1385]
    yaw: 1.678
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj40
    shape: cylinder
    radius: 0.016
    height: 0.089
    position: [0.388, 0.2335, 0.1445]
    yaw: -2.998
    on: table
    mass: 0.12
    color: [0.55, 0.35, 0.75, 1]
goal:
  - (holding ?arm red)
