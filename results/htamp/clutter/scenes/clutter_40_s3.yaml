name: clutter_40_s3_v3
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 40 objects, side grasps only; seed 3, variant 3."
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
    position: [0.388, 0.001, 0.1535]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.017
    height: 0.098
    position: [0.449, 0.041, 0.149]
    yaw: 0.58
    on: table
    mass: 0.09
    color: [0.15, 0.65, 0.3, 1]
  - name: obj02
    shape: box
    size: [0.027, 0.034, 0.115]
    position: [0.3945, 0.07, 0.1575]
    yaw: 1.478
    on: table
    mass: 0.2
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj03
    shape: box
    size: [0.035, 0.029, 0.116]
    position: [0.337, 0.0505, 0.158]
    yaw: 2.376
    on: table
    mass: 0.15
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj04
    shape: cylinder
    radius: 0.0165
    height: 0.101
    position: [0.313, -0.009, 0.1505]
    yaw: -3.010185307
    on: table
    mass: 0.155
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj05
    shape: cylinder
    radius: 0.017
    height: 0.104
    position: [0.349, -0.0635, 0.152]
    yaw: -2.112185307
    on: table
    mass: 0.125
    color: [0.15, 0.65, 0.3, 1]
  - name: obj06
    shape: box
    size: [0.032, 0.028, 0.112]
    position: [0.414, -0.0685, 0.156]
    yaw: -1.215185307
    on: table
    mass: 0.17
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj07
    shape: cylinder
    radius: 0.0135
    height: 0.097
    position: [0.4565, -0.0215, 0.1485]
    yaw: -0.3171853072
    on: table
    mass: 0.075
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj08
    shape: cylinder
    radius: 0.0175
    height: 0.076
    position: [0.441, 0.433, 0.138]
    yaw: -0.072
    on: table
    mass: 0.14
    color: [0.45, 0.3, 0.2, 1]
  - name: obj09
    shape: box
    size: [0.034, 0.034, 0.077]
    position: [0.4745, -0.438, 0.1385]
    yaw: 0.147
    on: table
    mass: 0.13
    color: [0.45, 0.3, 0.2, 1]
  - name: obj10
    shape: cylinder
    radius: 0.0155
    height: 0.074
    position: [0.495, 0.4125, 0.137]
    yaw: -2.024
    on: table
    mass: 0.19
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj11
    shape: cylinder
    radius: 0.0145
    height: 0.073
    position: [0.523, -0.417, 0.1365]
    yaw: 0.55
    on: table
    mass: 0.175
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj12
    shape: box
    size: [0.029, 0.031, 0.069]
    position: [0.5065, 0.454, 0.1345]
    yaw: 1.232
    on: table
    mass: 0.06
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj13
    shape: box
    size: [0.034, 0.041, 0.067]
    position: [0.4195, -0.4275, 0.1335]
    yaw: -0.121
    on: table
    mass: 0.16
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj14
    shape: cylinder
    radius: 0.017
    height: 0.081
    position: [0.316, -0.2565, 0.1405]
    yaw: 0.893
    on: table
    mass: 0.155
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj15
    shape: cylinder
    radius: 0.0155
    height: 0.081
    position: [0.446, 0.3395, 0.1405]
    yaw: 2.988
    on: table
    mass: 0.175
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj16
    shape: box
    size: [0.03, 0.031, 0.103]
    position: [0.36, -0.232, 0.1515]
    yaw: 2.764
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj17
    shape: box
    size: [0.025, 0.04, 0.061]
    position: [0.411, -0.1515, 0.1305]
    yaw: 1.23
    on: table
    mass: 0.085
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj18
    shape: cylinder
    radius: 0.0195
    height: 0.065
    position: [0.427, 0.1245, 0.1325]
    yaw: 0.928
    on: table
    mass: 0.105
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj19
    shape: box
    size: [0.032, 0.038, 0.067]
    position: [0.269, 0.2365, 0.1335]
    yaw: -0.732
    on: table
    mass: 0.1
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj20
    shape: cylinder
    radius: 0.017
    height: 0.093
    position: [0.4965, 0.1165, 0.1465]
    yaw: -2.568
    on: table
    mass: 0.12
    color: [0.9, 0.55, 0.2, 1]
  - name: obj21
    shape: cylinder
    radius: 0.017
    height: 0.119
    position: [0.428, 0.2475, 0.1595]
    yaw: -2.229
    on: table
    mass: 0.185
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj22
    shape: box
    size: [0.036, 0.04, 0.061]
    position: [0.4905, 0.2685, 0.1305]
    yaw: 1.91
    on: table
    mass: 0.07
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj23
    shape: cylinder
    radius: 0.016
    height: 0.096
    position: [0.3325, -0.3255, 0.148]
    yaw: 1.746
    on: table
    mass: 0.2
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj24
    shape: cylinder
    radius: 0.0205
    height: 0.071
    position: [0.494, -0.249, 0.1355]
    yaw: 2.326
    on: table
    mass: 0.185
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj25
    shape: cylinder
    radius: 0.018
    height: 0.067
    position: [0.2975, 0.297, 0.1335]
    yaw: 1.91
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj26
    shape: cylinder
    radius: 0.0145
    height: 0.103
    position: [0.423, 0.1765, 0.1515]
    yaw: 2.374
    on: table
    mass: 0.14
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj27
    shape: box
    size: [0.032, 0.035, 0.069]
    position: [0.3615, 0.314, 0.1345]
    yaw: 0.975
    on: table
    mass: 0.165
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj28
    shape: cylinder
    radius: 0.0155
    height: 0.068
    position: [0.3585, 0.2655, 0.134]
    yaw: -0.751
    on: table
    mass: 0.115
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj29
    shape: cylinder
    radius: 0.016
    height: 0.064
    position: [0.4725, 0.179, 0.132]
    yaw: 0.112
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj30
    shape: cylinder
    radius: 0.0155
    height: 0.115
    position: [0.256, -0.3275, 0.1575]
    yaw: 0.761
    on: table
    mass: 0.15
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj31
    shape: box
    size: [0.032, 0.033, 0.108]
    position: [0.4495, -0.2085, 0.154]
    yaw: 2.39
    on: table
    mass: 0.1
    color: [0.6, 0.6, 0.6, 1]
  - name: obj32
    shape: cylinder
    radius: 0.015
    height: 0.116
    position: [0.4985, -0.3245, 0.158]
    yaw: -1.757
    on: table
    mass: 0.16
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj33
    shape: cylinder
    radius: 0.0185
    height: 0.08
    position: [0.5, -0.1055, 0.14]
    yaw: -1.805
    on: table
    mass: 0.085
    color: [0.2, 0.45, 0.85, 1]
  - name: obj34
    shape: box
    size: [0.037, 0.032, 0.061]
    position: [0.3965, -0.3055, 0.1305]
    yaw: 0.808
    on: table
    mass: 0.12
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj35
    shape: cylinder
    radius: 0.0125
    height: 0.068
    position: [0.238, -0.095, 0.134]
    yaw: -1.787
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj36
    shape: box
    size: [0.027, 0.031, 0.106]
    position: [0.476, -0.171, 0.153]
    yaw: 2.223
    on: table
    mass: 0.09
    color: [0.2, 0.7, 0.75, 1]
  - name: obj37
    shape: box
    size: [0.026, 0.026, 0.106]
    position: [0.4555, -0.1215, 0.153]
    yaw: 1.007
    on: table
    mass: 0.08
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj38
    shape: box
    size: [0.025, 0.039, 0.113]
    position: [0.369, 0.1325, 0.1565]
    yaw: -1.215
    on: table
    mass: 0.08
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj39
    shape: cylinder
    radius: 0.0145
    height: 0.088
    position: [0.285, -0.2935, 0.144]
    yaw: -1.281
    on: table
    mass: 0.115
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj40
    shape: cylinder
    radius: 0.0195
    height: 0.113
    position: [0.322, 0.1865, 0.1565]
    yaw: 1.063
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
goal:
  - (holding ?arm red)
