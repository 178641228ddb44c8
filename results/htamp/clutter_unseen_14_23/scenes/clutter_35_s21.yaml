name: clutter_35_s21_v4
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 21, variant 4."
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
    height: 0.097
    position: [0.401, 0, 0.1485]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.014
    height: 0.09
    position: [0.4695, 0.026, 0.145]
    yaw: 0.36
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj02
    shape: box
    size: [0.029, 0.03, 0.105]
    position: [0.4225, 0.0655, 0.1525]
    yaw: 1.258
    on: table
    mass: 0.085
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj03
    shape: box
    size: [0.026, 0.031, 0.09]
    position: [0.3635, 0.0565, 0.145]
    yaw: 2.155
    on: table
    mass: 0.055
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj04
    shape: box
    size: [0.032, 0.029, 0.109]
    position: [0.332, 0.006, 0.1545]
    yaw: 3.053
    on: table
    mass: 0.07
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj05
    shape: box
    size: [0.035, 0.029, 0.106]
    position: [0.3505, -0.053, 0.153]
    yaw: -2.333185307
    on: table
    mass: 0.085
    color: [0.15, 0.65, 0.3, 1]
  - name: obj06
    shape: cylinder
    radius: 0.015
    height: 0.118
    position: [0.411, -0.0725, 0.159]
    yaw: -1.435185307
    on: table
    mass: 0.14
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj07
    shape: cylinder
    radius: 0.014
    height: 0.118
    position: [0.461, -0.036, 0.159]
    yaw: -0.5371853072
    on: table
    mass: 0.185
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj08
    shape: cylinder
    radius: 0.018
    height: 0.079
    position: [0.5175, 0.422, 0.1395]
    yaw: -2.788
    on: table
    mass: 0.16
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj09
    shape: box
    size: [0.03, 0.029, 0.075]
    position: [0.4445, -0.4505, 0.1375]
    yaw: -0.654
    on: table
    mass: 0.18
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj10
    shape: box
    size: [0.037, 0.031, 0.078]
    position: [0.453, 0.4505, 0.139]
    yaw: -2.015
    on: table
    mass: 0.13
    color: [0.55, 0.35, 0.75, 1]
  - name: obj11
    shape: cylinder
    radius: 0.019
    height: 0.068
    position: [0.478, -0.42, 0.134]
    yaw: 2.474
    on: table
    mass: 0.075
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj12
    shape: cylinder
    radius: 0.0155
    height: 0.072
    position: [0.4185, 0.4145, 0.136]
    yaw: 0.968
    on: table
    mass: 0.135
    color: [0.95, 0.8, 0.15, 1]
  - name: obj13
    shape: cylinder
    radius: 0.0145
    height: 0.063
    position: [0.517, -0.4505, 0.1315]
    yaw: -0.066
    on: table
    mass: 0.14
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj14
    shape: box
    size: [0.037, 0.04, 0.067]
    position: [0.296, -0.2745, 0.1335]
    yaw: -3.058
    on: table
    mass: 0.055
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj15
    shape: box
    size: [0.026, 0.039, 0.083]
    position: [0.408, -0.156, 0.1415]
    yaw: -0.073
    on: table
    mass: 0.195
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj16
    shape: cylinder
    radius: 0.016
    height: 0.077
    position: [0.484, 0.1415, 0.1385]
    yaw: 2.42
    on: table
    mass: 0.1
    color: [0.2, 0.7, 0.75, 1]
  - name: obj17
    shape: cylinder
    radius: 0.021
    height: 0.072
    position: [0.4255, 0.1295, 0.136]
    yaw: -1.253
    on: table
    mass: 0.125
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj18
    shape: box
    size: [0.037, 0.028, 0.065]
    position: [0.364, 0.2995, 0.1325]
    yaw: 2.507
    on: table
    mass: 0.06
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj19
    shape: box
    size: [0.038, 0.033, 0.12]
    position: [0.449, 0.3235, 0.16]
    yaw: 2.001
    on: table
    mass: 0.175
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj20
    shape: box
    size: [0.029, 0.029, 0.112]
    position: [0.4205, -0.2105, 0.156]
    yaw: -1.011
    on: table
    mass: 0.135
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj21
    shape: cylinder
    radius: 0.013
    height: 0.11
    position: [0.3815, -0.3315, 0.155]
    yaw: -2.878
    on: table
    mass: 0.19
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj22
    shape: box
    size: [0.037, 0.04, 0.07]
    position: [0.4845, -0.148, 0.135]
    yaw: 0.555
    on: table
    mass: 0.06
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj23
    shape: cylinder
    radius: 0.0155
    height: 0.115
    position: [0.319, -0.212, 0.1575]
    yaw: -1.1
    on: table
    mass: 0.075
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj24
    shape: cylinder
    radius: 0.02
    height: 0.119
    position: [0.413, 0.273, 0.1595]
    yaw: 2.61
    on: table
    mass: 0.12
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj25
    shape: box
    size: [0.032, 0.027, 0.084]
    position: [0.36, -0.2605, 0.142]
    yaw: 1.119
    on: table
    mass: 0.18
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj26
    shape: box
    size: [0.026, 0.037, 0.069]
    position: [0.357, 0.214, 0.1345]
    yaw: 2.026
    on: table
    mass: 0.065
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj27
    shape: cylinder
    radius: 0.02
    height: 0.067
    position: [0.4625, -0.297, 0.1335]
    yaw: 2.558
    on: table
    mass: 0.08
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj28
    shape: cylinder
    radius: 0.0185
    height: 0.112
    position: [0.417, 0.199, 0.156]
    yaw: -2.78
    on: table
    mass: 0.16
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj29
    shape: box
    size: [0.028, 0.028, 0.09]
    position: [0.481, 0.2805, 0.145]
    yaw: 1.365
    on: table
    mass: 0.165
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj30
    shape: cylinder
    radius: 0.0155
    height: 0.088
    position: [0.4805, 0.223, 0.144]
    yaw: -2.076
    on: table
    mass: 0.125
    color: [0.55, 0.35, 0.75, 1]
  - name: obj31
    shape: box
    size: [0.03, 0.03, 0.075]
    position: [0.3385, 0.259, 0.1375]
    yaw: 0.724
    on: table
    mass: 0.075
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj32
    shape: cylinder
    radius: 0.016
    height: 0.064
    position: [0.363, -0.2065, 0.132]
    yaw: 0.794
    on: table
    mass: 0.195
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj33
    shape: box
    size: [0.03, 0.032, 0.077]
    position: [0.473, 0.0775, 0.1385]
    yaw: -1.442
    on: table
    mass: 0.15
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj34
    shape: box
    size: [0.027, 0.031, 0.087]
    position: [0.3375, -0.3285, 0.1435]
    yaw: -0.356
    on: table
    mass: 0.055
    color: [0.6, 0.6, 0.6, 1]
    features: [light]
  - name: obj35
    shape: box
    size: [0.03, 0.028, 0.08]
    position: [0.4255, -0.2595, 0.14]
    yaw: 0.713
    on: table
    mass: 0.15
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
goal:
  - (holding ?arm red)
