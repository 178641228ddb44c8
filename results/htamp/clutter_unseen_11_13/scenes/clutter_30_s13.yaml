name: clutter_30_s13_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 13, variant 1."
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
    height: 0.105
    position: [0.405, 0.016, 0.1525]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.016
    height: 0.113
    position: [0.47, 0.0355, 0.1565]
    yaw: 0.293
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj02
    shape: cylinder
    radius: 0.0155
    height: 0.119
    position: [0.4295, 0.0775, 0.1595]
    yaw: 1.191
    on: table
    mass: 0.065
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj03
    shape: cylinder
    radius: 0.015
    height: 0.112
    position: [0.3715, 0.075, 0.156]
    yaw: 2.088
    on: table
    mass: 0.185
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj04
    shape: cylinder
    radius: 0.0165
    height: 0.087
    position: [0.336, 0.027, 0.1435]
    yaw: 2.986
    on: table
    mass: 0.155
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj05
    shape: cylinder
    radius: 0.015
    height: 0.091
    position: [0.3515, -0.033, 0.1455]
    yaw: -2.400185307
    on: table
    mass: 0.2
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj06
    shape: box
    size: [0.032, 0.032, 0.096]
    position: [0.41, -0.0555, 0.148]
    yaw: -1.502185307
    on: table
    mass: 0.135
    color: [0.95, 0.8, 0.15, 1]
  - name: obj07
    shape: box
    size: [0.032, 0.028, 0.085]
    position: [0.46, -0.022, 0.1425]
    yaw: -0.6041853072
    on: table
    mass: 0.15
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj08
    shape: box
    size: [0.031, 0.04, 0.06]
    position: [0.461, 0.4425, 0.13]
    yaw: 0.81
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj09
    shape: cylinder
    radius: 0.0125
    height: 0.078
    position: [0.442, -0.4165, 0.139]
    yaw: -2.606
    on: table
    mass: 0.09
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj10
    shape: cylinder
    radius: 0.0195
    height: 0.065
    position: [0.516, 0.4415, 0.1325]
    yaw: -0.51
    on: table
    mass: 0.12
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj11
    shape: cylinder
    radius: 0.016
    height: 0.067
    position: [0.497, -0.4285, 0.1335]
    yaw: -0.288
    on: table
    mass: 0.13
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj12
    shape: cylinder
    radius: 0.0145
    height: 0.061
    position: [0.424, 0.4205, 0.1305]
    yaw: -1.7
    on: table
    mass: 0.135
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj13
    shape: box
    size: [0.036, 0.029, 0.07]
    position: [0.4495, -0.454, 0.135]
    yaw: 3.095
    on: table
    mass: 0.075
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj14
    shape: cylinder
    radius: 0.018
    height: 0.089
    position: [0.3315, -0.2355, 0.1445]
    yaw: -0.539
    on: table
    mass: 0.14
    color: [0.2, 0.45, 0.85, 1]
  - name: obj15
    shape: cylinder
    radius: 0.019
    height: 0.08
    position: [0.395, -0.182, 0.14]
    yaw: 2.088
    on: table
    mass: 0.055
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj16
    shape: cylinder
    radius: 0.0175
    height: 0.1
    position: [0.426, 0.133, 0.15]
    yaw: 0.521
    on: table
    mass: 0.055
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj17
    shape: box
    size: [0.042, 0.025, 0.097]
    position: [0.332, -0.301, 0.1485]
    yaw: -2.69
    on: table
    mass: 0.13
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj18
    shape: box
    size: [0.04, 0.026, 0.095]
    position: [0.4515, -0.284, 0.1475]
    yaw: -1.197
    on: table
    mass: 0.085
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj19
    shape: box
    size: [0.038, 0.033, 0.065]
    position: [0.3825, 0.3165, 0.1325]
    yaw: 2.353
    on: table
    mass: 0.14
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj20
    shape: cylinder
    radius: 0.016
    height: 0.078
    position: [0.3695, 0.2375, 0.139]
    yaw: 1.478
    on: table
    mass: 0.08
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj21
    shape: cylinder
    radius: 0.016
    height: 0.116
    position: [0.4715, 0.128, 0.158]
    yaw: -2.152
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj22
    shape: cylinder
    radius: 0.016
    height: 0.101
    position: [0.469, -0.2185, 0.1505]
    yaw: 2.344
    on: table
    mass: 0.16
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj23
    shape: cylinder
    radius: 0.018
    height: 0.065
    position: [0.29, -0.2555, 0.1325]
    yaw: 2.114
    on: table
    mass: 0.125
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj24
    shape: box
    size: [0.025, 0.038, 0.065]
    position: [0.492, -0.118, 0.1325]
    yaw: -1.832
    on: table
    mass: 0.07
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj25
    shape: box
    size: [0.031, 0.036, 0.066]
    position: [0.346, -0.1595, 0.133]
    yaw: 2.645
    on: table
    mass: 0.15
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj26
    shape: box
    size: [0.036, 0.032, 0.084]
    position: [0.413, -0.123, 0.142]
    yaw: 1.002
    on: table
    mass: 0.07
    color: [0.6, 0.6, 0.6, 1]
    features: [light]
  - name: obj27
    shape: box
    size: [0.04, 0.029, 0.1]
    position: [0.3905, -0.33, 0.15]
    yaw: -2.274
    on: table
    mass: 0.145
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj28
    shape: cylinder
    radius: 0.0185
    height: 0.08
    position: [0.485, -0.326, 0.14]
    yaw: -3.066
    on: table
    mass: 0.1
    color: [0.45, 0.3, 0.2, 1]
  - name: obj29
    shape: box
    size: [0.038, 0.035, 0.086]
    position: [0.4925, 0.2705, 0.143]
    yaw: 0.876
    on: table
    mass: 0.065
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj30
    shape: cylinder
    radius: 0.0135
    height: 0.094
    position: [0.3335, 0.2865, 0.147]
    yaw: -1.866
    on: table
    mass: 0.14
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
goal:
  - (holding ?arm red)
