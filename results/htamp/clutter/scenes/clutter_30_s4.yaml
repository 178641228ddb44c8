name: clutter_30_s4_v12
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 4, variant 12."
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
    radius: 0.02
    height: 0.1
    position: [0.382, -0.017, 0.15]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.013
    height: 0.119
    position: [0.4535, -0.0085, 0.1595]
    yaw: 0.121
    on: table
    mass: 0.12
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj02
    shape: box
    size: [0.027, 0.035, 0.086]
    position: [0.42, 0.045, 0.143]
    yaw: 1.019
    on: table
    mass: 0.07
    color: [0.2, 0.45, 0.85, 1]
    features: [light]
  - name: obj03
    shape: box
    size: [0.027, 0.032, 0.118]
    position: [0.357, 0.052, 0.159]
    yaw: 1.916
    on: table
    mass: 0.135
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj04
    shape: cylinder
    radius: 0.0145
    height: 0.109
    position: [0.3095, 0.0075, 0.1545]
    yaw: 2.814
    on: table
    mass: 0.125
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj05
    shape: box
    size: [0.036, 0.026, 0.09]
    position: [0.312, -0.0615, 0.145]
    yaw: -2.572185307
    on: table
    mass: 0.13
    color: [0.45, 0.3, 0.2, 1]
  - name: obj06
    shape: box
    size: [0.031, 0.036, 0.116]
    position: [0.3735, -0.098, 0.158]
    yaw: -1.674185307
    on: table
    mass: 0.115
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj07
    shape: box
    size: [0.034, 0.031, 0.089]
    position: [0.439, -0.073, 0.1445]
    yaw: -0.7771853072
    on: table
    mass: 0.105
    color: [0.45, 0.3, 0.2, 1]
  - name: obj08
    shape: cylinder
    radius: 0.013
    height: 0.077
    position: [0.512, 0.447, 0.1385]
    yaw: 3.133
    on: table
    mass: 0.165
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj09
    shape: box
    size: [0.037, 0.041, 0.061]
    position: [0.5025, -0.4445, 0.1305]
    yaw: 1.767
    on: table
    mass: 0.18
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.0155
    height: 0.079
    position: [0.444, 0.454, 0.1395]
    yaw: -1.891
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
  - name: obj11
    shape: cylinder
    radius: 0.0165
    height: 0.077
    position: [0.4175, -0.4565, 0.1385]
    yaw: 1.059
    on: table
    mass: 0.17
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj12
    shape: cylinder
    radius: 0.013
    height: 0.07
    position: [0.4245, 0.417, 0.135]
    yaw: -1.113
    on: table
    mass: 0.145
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj13
    shape: cylinder
    radius: 0.014
    height: 0.064
    position: [0.449, -0.4235, 0.132]
    yaw: -3.028
    on: table
    mass: 0.06
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj14
    shape: box
    size: [0.036, 0.039, 0.074]
    position: [0.4775, -0.113, 0.137]
    yaw: -0.977
    on: table
    mass: 0.165
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj15
    shape: cylinder
    radius: 0.0155
    height: 0.113
    position: [0.402, 0.1945, 0.1565]
    yaw: 2.19
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj16
    shape: cylinder
    radius: 0.02
    height: 0.088
    position: [0.424, 0.2625, 0.144]
    yaw: -0.256
    on: table
    mass: 0.14
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj17
    shape: cylinder
    radius: 0.02
    height: 0.074
    position: [0.3765, -0.202, 0.137]
    yaw: 0.944
    on: table
    mass: 0.185
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj18
    shape: box
    size: [0.025, 0.039, 0.088]
    position: [0.248, -0.2385, 0.144]
    yaw: -1.912
    on: table
    mass: 0.1
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj19
    shape: cylinder
    radius: 0.0205
    height: 0.088
    position: [0.3245, -0.1715, 0.144]
    yaw: 3.115
    on: table
    mass: 0.055
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj20
    shape: cylinder
    radius: 0.0185
    height: 0.11
    position: [0.3075, -0.309, 0.155]
    yaw: -0.276
    on: table
    mass: 0.135
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj21
    shape: box
    size: [0.026, 0.027, 0.077]
    position: [0.2975, 0.332, 0.1385]
    yaw: -1.924
    on: table
    mass: 0.08
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj22
    shape: cylinder
    radius: 0.0185
    height: 0.087
    position: [0.368, -0.146, 0.1435]
    yaw: -2.763
    on: table
    mass: 0.16
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj23
    shape: cylinder
    radius: 0.0125
    height: 0.077
    position: [0.262, -0.336, 0.1385]
    yaw: 2.257
    on: table
    mass: 0.15
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj24
    shape: cylinder
    radius: 0.0165
    height: 0.067
    position: [0.4775, 0.074, 0.1335]
    yaw: 2.134
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj25
    shape: box
    size: [0.038, 0.036, 0.06]
    position: [0.4035, -0.267, 0.13]
    yaw: 2.922
    on: table
    mass: 0.155
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj26
    shape: cylinder
    radius: 0.0175
    height: 0.103
    position: [0.457, 0.336, 0.1515]
    yaw: -1.061
    on: table
    mass: 0.195
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj27
    shape: box
    size: [0.028, 0.029, 0.116]
    position: [0.391, -0.318, 0.158]
    yaw: -2.649
    on: table
    mass: 0.17
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj28
    shape: cylinder
    radius: 0.0135
    height: 0.115
    position: [0.449, -0.306, 0.1575]
    yaw: -1.121
    on: table
    mass: 0.19
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj29
    shape: cylinder
    radius: 0.0185
    height: 0.111
    position: [0.4215, 0.1195, 0.1555]
    yaw: -2.429
    on: table
    mass: 0.2
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj30
    shape: cylinder
    radius: 0.0155
    height: 0.096
    position: [0.475, 0.163, 0.148]
    yaw: -1.956
    on: table
    mass: 0.05
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
goal:
  - (holding ?arm red)
