name: clutter_30_s14
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 14."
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
    radius: 0.0195
    height: 0.101
    position: [0.391, -0.003, 0.1505]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.013
    height: 0.097
    position: [0.4445, 0.043, 0.1485]
    yaw: 0.711
    on: table
    mass: 0.185
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj02
    shape: cylinder
    radius: 0.0155
    height: 0.09
    position: [0.3885, 0.0665, 0.145]
    yaw: 1.608
    on: table
    mass: 0.155
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj03
    shape: cylinder
    radius: 0.014
    height: 0.115
    position: [0.3305, 0.0415, 0.1575]
    yaw: 2.506
    on: table
    mass: 0.2
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj04
    shape: cylinder
    radius: 0.015
    height: 0.12
    position: [0.324, -0.021, 0.16]
    yaw: -2.879185307
    on: table
    mass: 0.17
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj05
    shape: box
    size: [0.028, 0.035, 0.097]
    position: [0.362, -0.069, 0.1485]
    yaw: -1.982185307
    on: table
    mass: 0.055
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj06
    shape: box
    size: [0.027, 0.031, 0.119]
    position: [0.425, -0.0675, 0.1595]
    yaw: -1.084185307
    on: table
    mass: 0.12
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj07
    shape: box
    size: [0.028, 0.026, 0.107]
    position: [0.464, -0.017, 0.1535]
    yaw: -0.1871853072
    on: table
    mass: 0.15
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj08
    shape: cylinder
    radius: 0.014
    height: 0.076
    position: [0.4325, 0.4595, 0.138]
    yaw: 2.709
    on: table
    mass: 0.12
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj09
    shape: box
    size: [0.034, 0.035, 0.063]
    position: [0.491, -0.4345, 0.1315]
    yaw: 2.067
    on: table
    mass: 0.12
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj10
    shape: cylinder
    radius: 0.0195
    height: 0.061
    position: [0.476, 0.448, 0.1305]
    yaw: -3.039
    on: table
    mass: 0.09
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj11
    shape: cylinder
    radius: 0.016
    height: 0.073
    position: [0.4205, -0.426, 0.1365]
    yaw: -1.291
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj12
    shape: cylinder
    radius: 0.0185
    height: 0.07
    position: [0.4385, 0.4145, 0.135]
    yaw: -0.976
    on: table
    mass: 0.13
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj13
    shape: cylinder
    radius: 0.017
    height: 0.067
    position: [0.4525, -0.457, 0.1335]
    yaw: 1.841
    on: table
    mass: 0.155
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj14
    shape: box
    size: [0.031, 0.029, 0.068]
    position: [0.4155, 0.1415, 0.134]
    yaw: 1.179
    on: table
    mass: 0.16
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj15
    shape: cylinder
    radius: 0.021
    height: 0.062
    position: [0.353, 0.143, 0.131]
    yaw: 2.531
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj16
    shape: cylinder
    radius: 0.016
    height: 0.065
    position: [0.2795, 0.249, 0.1325]
    yaw: 1.796
    on: table
    mass: 0.11
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj17
    shape: box
    size: [0.033, 0.03, 0.08]
    position: [0.335, 0.1865, 0.14]
    yaw: -2.728
    on: table
    mass: 0.11
    color: [0.15, 0.65, 0.3, 1]
  - name: obj18
    shape: cylinder
    radius: 0.0195
    height: 0.082
    position: [0.3875, -0.2925, 0.141]
    yaw: -2.925
    on: table
    mass: 0.075
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj19
    shape: cylinder
    radius: 0.015
    height: 0.113
    position: [0.484, -0.23, 0.1565]
    yaw: -2.9
    on: table
    mass: 0.18
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj20
    shape: box
    size: [0.027, 0.035, 0.077]
    position: [0.472, 0.336, 0.1385]
    yaw: -2.16
    on: table
    mass: 0.135
    color: [0.9, 0.55, 0.2, 1]
  - name: obj21
    shape: cylinder
    radius: 0.0205
    height: 0.117
    position: [0.466, 0.0885, 0.1585]
    yaw: 0.597
    on: table
    mass: 0.06
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj22
    shape: box
    size: [0.035, 0.038, 0.079]
    position: [0.33, 0.269, 0.1395]
    yaw: 1.229
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj23
    shape: cylinder
    radius: 0.0155
    height: 0.096
    position: [0.5005, 0.2455, 0.148]
    yaw: -2.912
    on: table
    mass: 0.075
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj24
    shape: box
    size: [0.035, 0.041, 0.095]
    position: [0.3365, 0.3275, 0.1475]
    yaw: -3.132
    on: table
    mass: 0.08
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj25
    shape: cylinder
    radius: 0.019
    height: 0.089
    position: [0.493, -0.144, 0.1445]
    yaw: -1.038
    on: table
    mass: 0.085
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj26
    shape: cylinder
    radius: 0.0155
    height: 0.112
    position: [0.3875, 0.2285, 0.156]
    yaw: -1.155
    on: table
    mass: 0.07
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj27
    shape: cylinder
    radius: 0.013
    height: 0.063
    position: [0.2475, 0.3105, 0.1315]
    yaw: -0.297
    on: table
    mass: 0.195
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj28
    shape: box
    size: [0.034, 0.032, 0.081]
    position: [0.367, -0.3395, 0.1405]
    yaw: -1.766
    on: table
    mass: 0.14
    color: [0.6, 0.6, 0.6, 1]
  - name: obj29
    shape: cylinder
    radius: 0.019
    height: 0.064
    position: [0.282, 0.1835, 0.132]
    yaw: 1.344
    on: table
    mass: 0.125
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj30
    shape: box
    size: [0.032, 0.032, 0.076]
    position: [0.434, -0.1685, 0.138]
    yaw: -1.968
    on: table
    mass: 0.135
    color: [0.15, 0.65, 0.3, 1]
goal:
  - (holding ?arm red)
