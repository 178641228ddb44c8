name: clutter_30_s16_v5
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 16, variant 5."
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
    height: 0.101
    position: [0.413, 0.026, 0.1505]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.028, 0.033, 0.095]
    position: [0.4665, 0.067, 0.1475]
    yaw: 0.65
    on: table
    mass: 0.12
    color: [0.9, 0.55, 0.2, 1]
  - name: obj02
    shape: box
    size: [0.029, 0.029, 0.1]
    position: [0.4145, 0.0965, 0.15]
    yaw: 1.548
    on: table
    mass: 0.11
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj03
    shape: box
    size: [0.027, 0.027, 0.09]
    position: [0.3575, 0.0725, 0.145]
    yaw: 2.445
    on: table
    mass: 0.12
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj04
    shape: box
    size: [0.033, 0.035, 0.089]
    position: [0.3395, 0.011, 0.1445]
    yaw: -2.940185307
    on: table
    mass: 0.17
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj05
    shape: box
    size: [0.029, 0.033, 0.091]
    position: [0.3815, -0.036, 0.1455]
    yaw: -2.042185307
    on: table
    mass: 0.12
    color: [0.15, 0.65, 0.3, 1]
  - name: obj06
    shape: box
    size: [0.03, 0.027, 0.095]
    position: [0.442, -0.0375, 0.1475]
    yaw: -1.145185307
    on: table
    mass: 0.1
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj07
    shape: cylinder
    radius: 0.0175
    height: 0.09
    position: [0.4815, 0.0085, 0.145]
    yaw: -0.2471853072
    on: table
    mass: 0.065
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj08
    shape: cylinder
    radius: 0.0145
    height: 0.061
    position: [0.486, 0.42, 0.1305]
    yaw: -2.272
    on: table
    mass: 0.185
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj09
    shape: box
    size: [0.031, 0.033, 0.062]
    position: [0.4245, -0.4435, 0.131]
    yaw: 0.134
    on: table
    mass: 0.06
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj10
    shape: cylinder
    radius: 0.0175
    height: 0.065
    position: [0.4215, 0.4305, 0.1325]
    yaw: 1.814
    on: table
    mass: 0.185
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj11
    shape: cylinder
    radius: 0.018
    height: 0.062
    position: [0.512, -0.415, 0.131]
    yaw: 0.367
    on: table
    mass: 0.085
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj12
    shape: box
    size: [0.026, 0.033, 0.071]
    position: [0.521, 0.4445, 0.1355]
    yaw: -2.888
    on: table
    mass: 0.19
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj13
    shape: cylinder
    radius: 0.016
    height: 0.063
    position: [0.48, -0.4495, 0.1315]
    yaw: -2.38
    on: table
    mass: 0.08
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj14
    shape: box
    size: [0.034, 0.027, 0.066]
    position: [0.492, -0.2755, 0.133]
    yaw: -0.175
    on: table
    mass: 0.18
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj15
    shape: cylinder
    radius: 0.018
    height: 0.081
    position: [0.4855, 0.2665, 0.1405]
    yaw: 0.957
    on: table
    mass: 0.13
    color: [0.45, 0.3, 0.2, 1]
  - name: obj16
    shape: box
    size: [0.03, 0.033, 0.11]
    position: [0.3935, -0.2525, 0.155]
    yaw: -0.81
    on: table
    mass: 0.195
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj17
    shape: box
    size: [0.031, 0.037, 0.112]
    position: [0.3305, 0.206, 0.156]
    yaw: 2.528
    on: table
    mass: 0.075
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj18
    shape: cylinder
    radius: 0.0205
    height: 0.094
    position: [0.2435, 0.2755, 0.147]
    yaw: 2.972
    on: table
    mass: 0.065
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj19
    shape: box
    size: [0.036, 0.028, 0.105]
    position: [0.3845, -0.2065, 0.1525]
    yaw: 0.03
    on: table
    mass: 0.17
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj20
    shape: cylinder
    radius: 0.021
    height: 0.12
    position: [0.482, 0.134, 0.16]
    yaw: 2.766
    on: table
    mass: 0.125
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj21
    shape: cylinder
    radius: 0.017
    height: 0.106
    position: [0.4065, -0.1475, 0.153]
    yaw: -0.12
    on: table
    mass: 0.195
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj22
    shape: box
    size: [0.032, 0.038, 0.102]
    position: [0.4685, -0.128, 0.151]
    yaw: 1.45
    on: table
    mass: 0.19
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj23
    shape: box
    size: [0.028, 0.037, 0.081]
    position: [0.3985, -0.3225, 0.1405]
    yaw: -2.742
    on: table
    mass: 0.165
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj24
    shape: cylinder
    radius: 0.0125
    height: 0.087
    position: [0.286, -0.2795, 0.1435]
    yaw: 2.56
    on: table
    mass: 0.085
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj25
    shape: box
    size: [0.027, 0.037, 0.118]
    position: [0.309, 0.2845, 0.159]
    yaw: 2.779
    on: table
    mass: 0.09
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj26
    shape: cylinder
    radius: 0.016
    height: 0.105
    position: [0.2725, -0.332, 0.1525]
    yaw: 1.141
    on: table
    mass: 0.175
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj27
    shape: cylinder
    radius: 0.013
    height: 0.074
    position: [0.484, -0.0335, 0.137]
    yaw: 1.639
    on: table
    mass: 0.145
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj28
    shape: cylinder
    radius: 0.0185
    height: 0.061
    position: [0.4765, -0.2005, 0.1305]
    yaw: 1.786
    on: table
    mass: 0.16
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj29
    shape: cylinder
    radius: 0.0145
    height: 0.084
    position: [0.4735, 0.3365, 0.142]
    yaw: 0.897
    on: table
    mass: 0.115
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj30
    shape: box
    size: [0.032, 0.035, 0.077]
    position: [0.411, 0.1835, 0.1385]
    yaw: -0.528
    on: table
    mass: 0.05
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
goal:
  - (holding ?arm red)
