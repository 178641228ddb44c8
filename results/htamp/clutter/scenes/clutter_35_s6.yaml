name: clutter_35_s6_v6
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 6, variant 6."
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
    height: 0.099
    position: [0.404, -0.025, 0.1495]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.014
    height: 0.104
    position: [0.4675, 0.0005, 0.152]
    yaw: 0.384
    on: table
    mass: 0.08
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj02
    shape: box
    size: [0.03, 0.035, 0.097]
    position: [0.4235, 0.041, 0.1485]
    yaw: 1.281
    on: table
    mass: 0.18
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj03
    shape: box
    size: [0.033, 0.032, 0.107]
    position: [0.3605, 0.0375, 0.1535]
    yaw: 2.179
    on: table
    mass: 0.18
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj04
    shape: cylinder
    radius: 0.013
    height: 0.106
    position: [0.3385, -0.0205, 0.153]
    yaw: 3.077
    on: table
    mass: 0.165
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj05
    shape: box
    size: [0.029, 0.027, 0.114]
    position: [0.3575, -0.076, 0.157]
    yaw: -2.309185307
    on: table
    mass: 0.075
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj06
    shape: cylinder
    radius: 0.015
    height: 0.09
    position: [0.416, -0.0985, 0.145]
    yaw: -1.411185307
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj07
    shape: cylinder
    radius: 0.018
    height: 0.112
    position: [0.467, -0.0605, 0.156]
    yaw: -0.5141853072
    on: table
    mass: 0.07
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj08
    shape: box
    size: [0.037, 0.026, 0.076]
    position: [0.4275, 0.4145, 0.138]
    yaw: 2.791
    on: table
    mass: 0.11
    color: [0.2, 0.45, 0.85, 1]
  - name: obj09
    shape: cylinder
    radius: 0.017
    height: 0.078
    position: [0.4305, -0.4385, 0.139]
    yaw: 1.237
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
  - name: obj10
    shape: cylinder
    radius: 0.013
    height: 0.067
    position: [0.4935, 0.425, 0.1335]
    yaw: -0.726
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj11
    shape: cylinder
    radius: 0.0125
    height: 0.063
    position: [0.491, -0.414, 0.1315]
    yaw: 2.989
    on: table
    mass: 0.145
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj12
    shape: box
    size: [0.035, 0.034, 0.06]
    position: [0.454, 0.451, 0.13]
    yaw: -0.185
    on: table
    mass: 0.185
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj13
    shape: box
    size: [0.033, 0.038, 0.077]
    position: [0.491, -0.4565, 0.1385]
    yaw: -1.487
    on: table
    mass: 0.115
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj14
    shape: box
    size: [0.033, 0.036, 0.068]
    position: [0.4355, -0.2375, 0.134]
    yaw: 0.236
    on: table
    mass: 0.15
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj15
    shape: cylinder
    radius: 0.016
    height: 0.083
    position: [0.4415, 0.086, 0.1415]
    yaw: -0.574
    on: table
    mass: 0.095
    color: [0.45, 0.3, 0.2, 1]
  - name: obj16
    shape: box
    size: [0.026, 0.038, 0.065]
    position: [0.3065, 0.3375, 0.1325]
    yaw: 2.25
    on: table
    mass: 0.095
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj17
    shape: box
    size: [0.033, 0.031, 0.088]
    position: [0.3965, -0.1425, 0.144]
    yaw: 0.332
    on: table
    mass: 0.07
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj18
    shape: box
    size: [0.028, 0.033, 0.097]
    position: [0.343, 0.1905, 0.1485]
    yaw: -0.077
    on: table
    mass: 0.1
    color: [0.55, 0.35, 0.75, 1]
  - name: obj19
    shape: box
    size: [0.026, 0.032, 0.082]
    position: [0.2455, 0.327, 0.141]
    yaw: 1.903
    on: table
    mass: 0.09
    color: [0.15, 0.65, 0.3, 1]
  - name: obj20
    shape: cylinder
    radius: 0.0145
    height: 0.117
    position: [0.392, -0.257, 0.1585]
    yaw: -2.091
    on: table
    mass: 0.115
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj21
    shape: cylinder
    radius: 0.0135
    height: 0.083
    position: [0.2725, 0.2895, 0.1415]
    yaw: 1.653
    on: table
    mass: 0.115
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj22
    shape: cylinder
    radius: 0.019
    height: 0.091
    position: [0.4765, -0.131, 0.1455]
    yaw: 2.45
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj23
    shape: box
    size: [0.04, 0.037, 0.095]
    position: [0.3975, 0.2425, 0.1475]
    yaw: 0.377
    on: table
    mass: 0.13
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj24
    shape: cylinder
    radius: 0.0205
    height: 0.087
    position: [0.489, 0.19, 0.1435]
    yaw: -0.739
    on: table
    mass: 0.135
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj25
    shape: cylinder
    radius: 0.0165
    height: 0.102
    position: [0.3205, -0.2825, 0.151]
    yaw: -2.104
    on: table
    mass: 0.08
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj26
    shape: box
    size: [0.03, 0.04, 0.118]
    position: [0.47, 0.2455, 0.159]
    yaw: -1.713
    on: table
    mass: 0.115
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj27
    shape: box
    size: [0.036, 0.04, 0.111]
    position: [0.362, 0.3, 0.1555]
    yaw: 0.966
    on: table
    mass: 0.105
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj28
    shape: cylinder
    radius: 0.014
    height: 0.06
    position: [0.3155, 0.255, 0.13]
    yaw: -1.225
    on: table
    mass: 0.145
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj29
    shape: cylinder
    radius: 0.017
    height: 0.1
    position: [0.494, 0.1115, 0.15]
    yaw: -0.99
    on: table
    mass: 0.065
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj30
    shape: cylinder
    radius: 0.0145
    height: 0.098
    position: [0.4075, 0.1095, 0.149]
    yaw: 0.306
    on: table
    mass: 0.06
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj31
    shape: box
    size: [0.034, 0.031, 0.113]
    position: [0.492, -0.19, 0.1565]
    yaw: 1.311
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj32
    shape: box
    size: [0.035, 0.032, 0.095]
    position: [0.4345, 0.2905, 0.1475]
    yaw: -0.676
    on: table
    mass: 0.125
    color: [0.55, 0.35, 0.75, 1]
  - name: obj33
    shape: cylinder
    radius: 0.0185
    height: 0.09
    position: [0.4835, -0.2695, 0.145]
    yaw: -3.023
    on: table
    mass: 0.135
    color: [0.6, 0.6, 0.6, 1]
  - name: obj34
    shape: box
    size: [0.036, 0.03, 0.062]
    position: [0.371, -0.2155, 0.131]
    yaw: -0.154
    on: table
    mass: 0.105
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj35
    shape: box
    size: [0.025, 0.025, 0.062]
    position: [0.4215, 0.172, 0.131]
    yaw: 0.681
    on: table
    mass: 0.065
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
goal:
  - (holding ?arm red)
