name: clutter_40_s1_v13
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 40 objects, side grasps only; seed 1, variant 13."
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
    height: 0.108
    position: [0.381, -0.029, 0.154]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.014
    height: 0.107
    position: [0.4505, -0.005, 0.1535]
    yaw: 0.334
    on: table
    mass: 0.105
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj02
    shape: cylinder
    radius: 0.016
    height: 0.092
    position: [0.4075, 0.047, 0.146]
    yaw: 1.232
    on: table
    mass: 0.06
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj03
    shape: box
    size: [0.027, 0.035, 0.094]
    position: [0.3415, 0.0345, 0.147]
    yaw: 2.129
    on: table
    mass: 0.145
    color: [0.9, 0.55, 0.2, 1]
  - name: obj04
    shape: box
    size: [0.032, 0.035, 0.105]
    position: [0.3065, -0.0205, 0.1525]
    yaw: 3.027
    on: table
    mass: 0.19
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj05
    shape: cylinder
    radius: 0.0145
    height: 0.102
    position: [0.325, -0.085, 0.151]
    yaw: -2.358185307
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj06
    shape: box
    size: [0.028, 0.031, 0.118]
    position: [0.3895, -0.107, 0.159]
    yaw: -1.461185307
    on: table
    mass: 0.18
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj07
    shape: box
    size: [0.028, 0.033, 0.091]
    position: [0.444, -0.0685, 0.1455]
    yaw: -0.5631853072
    on: table
    mass: 0.195
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj08
    shape: box
    size: [0.035, 0.032, 0.065]
    position: [0.51, 0.453, 0.1325]
    yaw: 3.055
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj09
    shape: cylinder
    radius: 0.0195
    height: 0.079
    position: [0.4875, -0.4495, 0.1395]
    yaw: -1.523
    on: table
    mass: 0.135
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj10
    shape: box
    size: [0.026, 0.03, 0.076]
    position: [0.441, 0.4405, 0.138]
    yaw: 0.666
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj11
    shape: box
    size: [0.032, 0.028, 0.072]
    position: [0.4385, -0.443, 0.136]
    yaw: 2.937
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
  - name: obj12
    shape: cylinder
    radius: 0.015
    height: 0.065
    position: [0.474, 0.4125, 0.1325]
    yaw: -2.814
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj13
    shape: cylinder
    radius: 0.0185
    height: 0.067
    position: [0.5215, -0.415, 0.1335]
    yaw: 1.991
    on: table
    mass: 0.17
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj14
    shape: box
    size: [0.027, 0.039, 0.102]
    position: [0.3505, 0.3035, 0.151]
    yaw: 1.366
    on: table
    mass: 0.07
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj15
    shape: cylinder
    radius: 0.014
    height: 0.07
    position: [0.4505, 0.292, 0.135]
    yaw: 2.716
    on: table
    mass: 0.195
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj16
    shape: cylinder
    radius: 0.016
    height: 0.085
    position: [0.492, -0.175, 0.1425]
    yaw: -0.36
    on: table
    mass: 0.065
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj17
    shape: cylinder
    radius: 0.016
    height: 0.112
    position: [0.472, 0.178, 0.156]
    yaw: -2.876
    on: table
    mass: 0.085
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj18
    shape: cylinder
    radius: 0.0155
    height: 0.115
    position: [0.4385, -0.2295, 0.1575]
    yaw: -0.494
    on: table
    mass: 0.105
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj19
    shape: cylinder
    radius: 0.0165
    height: 0.103
    position: [0.238, -0.3, 0.1515]
    yaw: -2.965
    on: table
    mass: 0.075
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj20
    shape: cylinder
    radius: 0.02
    height: 0.105
    position: [0.3995, -0.288, 0.1525]
    yaw: 2.554
    on: table
    mass: 0.13
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj21
    shape: cylinder
    radius: 0.0195
    height: 0.105
    position: [0.354, -0.173, 0.1525]
    yaw: 1.015
    on: table
    mass: 0.18
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj22
    shape: box
    size: [0.025, 0.025, 0.079]
    position: [0.3115, 0.2685, 0.1395]
    yaw: -1.964
    on: table
    mass: 0.16
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj23
    shape: cylinder
    radius: 0.018
    height: 0.119
    position: [0.4995, 0.291, 0.1595]
    yaw: 2.271
    on: table
    mass: 0.13
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj24
    shape: cylinder
    radius: 0.0185
    height: 0.092
    position: [0.4965, 0.1275, 0.146]
    yaw: -2.314
    on: table
    mass: 0.09
    color: [0.2, 0.7, 0.75, 1]
  - name: obj25
    shape: box
    size: [0.028, 0.036, 0.083]
    position: [0.4085, 0.259, 0.1415]
    yaw: -2.964
    on: table
    mass: 0.11
    color: [0.2, 0.45, 0.85, 1]
  - name: obj26
    shape: box
    size: [0.027, 0.031, 0.119]
    position: [0.4335, -0.3395, 0.1595]
    yaw: 1.195
    on: table
    mass: 0.185
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj27
    shape: box
    size: [0.034, 0.025, 0.077]
    position: [0.4095, 0.172, 0.1385]
    yaw: -2.337
    on: table
    mass: 0.095
    color: [0.45, 0.3, 0.2, 1]
  - name: obj28
    shape: cylinder
    radius: 0.013
    height: 0.092
    position: [0.504, -0.29, 0.146]
    yaw: -2.002
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj29
    shape: cylinder
    radius: 0.019
    height: 0.084
    position: [0.47, 0.0765, 0.142]
    yaw: 0.508
    on: table
    mass: 0.165
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj30
    shape: cylinder
    radius: 0.02
    height: 0.076
    position: [0.343, -0.262, 0.138]
    yaw: 0.309
    on: table
    mass: 0.16
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj31
    shape: box
    size: [0.04, 0.027, 0.115]
    position: [0.4405, -0.1675, 0.1575]
    yaw: 2.96
    on: table
    mass: 0.185
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj32
    shape: cylinder
    radius: 0.0185
    height: 0.066
    position: [0.47, 0.341, 0.133]
    yaw: -0.972
    on: table
    mass: 0.11
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj33
    shape: box
    size: [0.026, 0.034, 0.08]
    position: [0.2795, -0.305, 0.14]
    yaw: 2.733
    on: table
    mass: 0.165
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj34
    shape: box
    size: [0.04, 0.033, 0.063]
    position: [0.3555, 0.206, 0.1315]
    yaw: 0.812
    on: table
    mass: 0.095
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj35
    shape: cylinder
    radius: 0.0145
    height: 0.067
    position: [0.265, 0.2905, 0.1335]
    yaw: -0.633
    on: table
    mass: 0.195
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj36
    shape: box
    size: [0.034, 0.029, 0.068]
    position: [0.4955, -0.0465, 0.134]
    yaw: 2.612
    on: table
    mass: 0.12
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj37
    shape: cylinder
    radius: 0.018
    height: 0.104
    position: [0.3795, 0.3415, 0.152]
    yaw: 3.093
    on: table
    mass: 0.095
    color: [0.9, 0.55, 0.2, 1]
  - name: obj38
    shape: box
    size: [0.038, 0.025, 0.097]
    position: [0.408, 0.112, 0.1485]
    yaw: -2.248
    on: table
    mass: 0.12
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj39
    shape: box
    size: [0.025, 0.034, 0.096]
    position: [0.2615, 0.335, 0.148]
    yaw: -1.008
    on: table
    mass: 0.13
    color: [0.45, 0.3, 0.2, 1]
  - name: obj40
    shape: box
    size: [0.034, 0.039, 0.113]
    position: [0.484, -0.103, 0.1565]
    yaw: -0.375
    on: table
    mass: 0.185
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
