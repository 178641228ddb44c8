name: clutter_40_s10_v27
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 40 objects, side grasps only; seed 10, variant 27."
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
    radius: 0.0185
    height: 0.107
    position: [0.417, 0.014, 0.1535]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0125
    height: 0.114
    position: [0.476, 0.031, 0.157]
    yaw: 0.282
    on: table
    mass: 0.1
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj02
    shape: cylinder
    radius: 0.015
    height: 0.088
    position: [0.44, 0.0695, 0.144]
    yaw: 1.18
    on: table
    mass: 0.05
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj03
    shape: cylinder
    radius: 0.013
    height: 0.086
    position: [0.386, 0.0695, 0.143]
    yaw: 2.078
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj04
    shape: cylinder
    radius: 0.016
    height: 0.102
    position: [0.3495, 0.0255, 0.151]
    yaw: 2.975
    on: table
    mass: 0.135
    color: [0.95, 0.8, 0.15, 1]
  - name: obj05
    shape: box
    size: [0.032, 0.026, 0.101]
    position: [0.369, -0.029, 0.1505]
    yaw: -2.410185307
    on: table
    mass: 0.12
    color: [0.55, 0.35, 0.75, 1]
  - name: obj06
    shape: cylinder
    radius: 0.0175
    height: 0.116
    position: [0.4205, -0.048, 0.158]
    yaw: -1.513185307
    on: table
    mass: 0.11
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj07
    shape: cylinder
    radius: 0.014
    height: 0.109
    position: [0.471, -0.024, 0.1545]
    yaw: -0.6151853072
    on: table
    mass: 0.165
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj08
    shape: cylinder
    radius: 0.016
    height: 0.061
    position: [0.4675, 0.4545, 0.1305]
    yaw: -3.03
    on: table
    mass: 0.115
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj09
    shape: cylinder
    radius: 0.016
    height: 0.078
    position: [0.454, -0.444, 0.139]
    yaw: 2.961
    on: table
    mass: 0.13
    color: [0.2, 0.7, 0.75, 1]
  - name: obj10
    shape: cylinder
    radius: 0.02
    height: 0.065
    position: [0.4235, 0.4235, 0.1325]
    yaw: -1.781
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj11
    shape: cylinder
    radius: 0.014
    height: 0.078
    position: [0.497, -0.4375, 0.139]
    yaw: -1.922
    on: table
    mass: 0.095
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj12
    shape: cylinder
    radius: 0.018
    height: 0.063
    position: [0.517, 0.447, 0.1315]
    yaw: 0.858
    on: table
    mass: 0.17
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj13
    shape: cylinder
    radius: 0.0165
    height: 0.078
    position: [0.42, -0.416, 0.139]
    yaw: -1.964
    on: table
    mass: 0.195
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj14
    shape: cylinder
    radius: 0.02
    height: 0.118
    position: [0.389, -0.273, 0.159]
    yaw: 0.278
    on: table
    mass: 0.085
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj15
    shape: box
    size: [0.038, 0.026, 0.062]
    position: [0.35, -0.1825, 0.131]
    yaw: -1.958
    on: table
    mass: 0.125
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj16
    shape: box
    size: [0.037, 0.041, 0.076]
    position: [0.385, 0.293, 0.138]
    yaw: 1.889
    on: table
    mass: 0.095
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj17
    shape: cylinder
    radius: 0.0165
    height: 0.08
    position: [0.4495, -0.324, 0.14]
    yaw: -0.641
    on: table
    mass: 0.08
    color: [0.2, 0.45, 0.85, 1]
    features: [light]
  - name: obj18
    shape: box
    size: [0.042, 0.026, 0.101]
    position: [0.346, -0.322, 0.1505]
    yaw: -1.248
    on: table
    mass: 0.18
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj19
    shape: box
    size: [0.038, 0.037, 0.061]
    position: [0.461, 0.152, 0.1305]
    yaw: 2.339
    on: table
    mass: 0.125
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj20
    shape: box
    size: [0.036, 0.033, 0.11]
    position: [0.414, 0.2025, 0.155]
    yaw: 1.264
    on: table
    mass: 0.2
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj21
    shape: cylinder
    radius: 0.021
    height: 0.104
    position: [0.2505, -0.297, 0.152]
    yaw: -2.543
    on: table
    mass: 0.12
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj22
    shape: cylinder
    radius: 0.019
    height: 0.112
    position: [0.2845, -0.335, 0.156]
    yaw: 2.084
    on: table
    mass: 0.05
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj23
    shape: box
    size: [0.039, 0.038, 0.079]
    position: [0.465, -0.072, 0.1395]
    yaw: 1.19
    on: table
    mass: 0.17
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj24
    shape: cylinder
    radius: 0.0175
    height: 0.085
    position: [0.4685, 0.213, 0.1425]
    yaw: 0.658
    on: table
    mass: 0.165
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj25
    shape: box
    size: [0.026, 0.033, 0.069]
    position: [0.451, -0.159, 0.1345]
    yaw: 1.752
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj26
    shape: cylinder
    radius: 0.013
    height: 0.096
    position: [0.4415, -0.224, 0.148]
    yaw: -1.493
    on: table
    mass: 0.165
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj27
    shape: box
    size: [0.038, 0.033, 0.08]
    position: [0.311, 0.316, 0.14]
    yaw: -2.394
    on: table
    mass: 0.135
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj28
    shape: box
    size: [0.026, 0.038, 0.08]
    position: [0.4565, -0.2745, 0.14]
    yaw: 2.201
    on: table
    mass: 0.07
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj29
    shape: cylinder
    radius: 0.021
    height: 0.093
    position: [0.3965, -0.155, 0.1465]
    yaw: -0.897
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj30
    shape: box
    size: [0.036, 0.036, 0.079]
    position: [0.4895, 0.087, 0.1395]
    yaw: -0.596
    on: table
    mass: 0.145
    color: [0.6, 0.6, 0.6, 1]
  - name: obj31
    shape: cylinder
    radius: 0.0185
    height: 0.084
    position: [0.499, -0.235, 0.142]
    yaw: 0.977
    on: table
    mass: 0.1
    color: [0.9, 0.55, 0.2, 1]
  - name: obj32
    shape: box
    size: [0.041, 0.036, 0.115]
    position: [0.2475, 0.2895, 0.1575]
    yaw: 0.819
    on: table
    mass: 0.13
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj33
    shape: cylinder
    radius: 0.0135
    height: 0.076
    position: [0.252, -0.2325, 0.138]
    yaw: 2.193
    on: table
    mass: 0.115
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj34
    shape: cylinder
    radius: 0.0135
    height: 0.069
    position: [0.307, -0.184, 0.1345]
    yaw: 2.094
    on: table
    mass: 0.18
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj35
    shape: box
    size: [0.037, 0.03, 0.092]
    position: [0.4135, -0.106, 0.146]
    yaw: 1.23
    on: table
    mass: 0.15
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj36
    shape: cylinder
    radius: 0.014
    height: 0.092
    position: [0.3375, -0.227, 0.146]
    yaw: 0.61
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj37
    shape: cylinder
    radius: 0.0135
    height: 0.109
    position: [0.396, -0.331, 0.1545]
    yaw: 0.293
    on: table
    mass: 0.18
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj38
    shape: box
    size: [0.029, 0.041, 0.085]
    position: [0.3065, -0.2785, 0.1425]
    yaw: -1.379
    on: table
    mass: 0.19
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj39
    shape: box
    size: [0.025, 0.026, 0.106]
    position: [0.4925, 0.3095, 0.153]
    yaw: -0.861
    on: table
    mass: 0.19
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj40
    shape: cylinder
    radius: 0.018
    height: 0.086
    position: [0.3885, -0.2135, 0.143]
    yaw: -1.89
    on: table
    mass: 0.165
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
goal:
  - (holding ?arm red)
