name: clutter_30_s7_v4
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 7, variant 4."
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
    height: 0.096
    position: [0.39, -0.013, 0.148]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.035, 0.031, 0.087]
    position: [0.46, 0.0015, 0.1435]
    yaw: 0.201
    on: table
    mass: 0.06
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj02
    shape: cylinder
    radius: 0.0155
    height: 0.1
    position: [0.4195, 0.0445, 0.15]
    yaw: 1.099
    on: table
    mass: 0.14
    color: [0.2, 0.7, 0.75, 1]
  - name: obj03
    shape: cylinder
    radius: 0.014
    height: 0.114
    position: [0.364, 0.044, 0.157]
    yaw: 1.997
    on: table
    mass: 0.18
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj04
    shape: cylinder
    radius: 0.013
    height: 0.105
    position: [0.3235, 0.004, 0.1525]
    yaw: 2.894
    on: table
    mass: 0.17
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj05
    shape: box
    size: [0.034, 0.034, 0.093]
    position: [0.334, -0.0555, 0.1465]
    yaw: -2.491185307
    on: table
    mass: 0.085
    color: [0.6, 0.6, 0.6, 1]
  - name: obj06
    shape: cylinder
    radius: 0.018
    height: 0.087
    position: [0.3885, -0.0805, 0.1435]
    yaw: -1.594185307
    on: table
    mass: 0.105
    color: [0.45, 0.3, 0.2, 1]
  - name: obj07
    shape: cylinder
    radius: 0.014
    height: 0.105
    position: [0.441, -0.0555, 0.1525]
    yaw: -0.6961853072
    on: table
    mass: 0.12
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj08
    shape: box
    size: [0.029, 0.026, 0.078]
    position: [0.4575, 0.426, 0.139]
    yaw: 1.007
    on: table
    mass: 0.135
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj09
    shape: cylinder
    radius: 0.0165
    height: 0.071
    position: [0.466, -0.4285, 0.1355]
    yaw: -0.839
    on: table
    mass: 0.11
    color: [0.15, 0.65, 0.3, 1]
  - name: obj10
    shape: cylinder
    radius: 0.0155
    height: 0.071
    position: [0.5215, 0.4155, 0.1355]
    yaw: -0.217
    on: table
    mass: 0.085
    color: [0.45, 0.3, 0.2, 1]
  - name: obj11
    shape: cylinder
    radius: 0.018
    height: 0.078
    position: [0.5055, -0.4525, 0.139]
    yaw: -3.074
    on: table
    mass: 0.06
    color: [0.2, 0.45, 0.85, 1]
    features: [light]
  - name: obj12
    shape: box
    size: [0.039, 0.027, 0.072]
    position: [0.5125, 0.455, 0.136]
    yaw: -2.77
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj13
    shape: box
    size: [0.025, 0.029, 0.073]
    position: [0.4225, -0.427, 0.1365]
    yaw: 1.506
    on: table
    mass: 0.17
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj14
    shape: cylinder
    radius: 0.015
    height: 0.06
    position: [0.2755, -0.258, 0.13]
    yaw: -2.842
    on: table
    mass: 0.195
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj15
    shape: box
    size: [0.034, 0.036, 0.069]
    position: [0.464, -0.2005, 0.1345]
    yaw: -2.221
    on: table
    mass: 0.075
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj16
    shape: box
    size: [0.03, 0.031, 0.093]
    position: [0.247, -0.2165, 0.1465]
    yaw: -2.915
    on: table
    mass: 0.19
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj17
    shape: box
    size: [0.036, 0.037, 0.078]
    position: [0.3465, -0.1805, 0.139]
    yaw: 2.248
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj18
    shape: cylinder
    radius: 0.0185
    height: 0.091
    position: [0.388, 0.32, 0.1455]
    yaw: -0.553
    on: table
    mass: 0.14
    color: [0.2, 0.45, 0.85, 1]
  - name: obj19
    shape: cylinder
    radius: 0.017
    height: 0.079
    position: [0.2575, 0.3395, 0.1395]
    yaw: -1.275
    on: table
    mass: 0.115
    color: [0.55, 0.35, 0.75, 1]
  - name: obj20
    shape: box
    size: [0.033, 0.037, 0.067]
    position: [0.408, -0.165, 0.1335]
    yaw: 1.563
    on: table
    mass: 0.06
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj21
    shape: box
    size: [0.027, 0.028, 0.116]
    position: [0.491, -0.0335, 0.158]
    yaw: -1.219
    on: table
    mass: 0.17
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj22
    shape: cylinder
    radius: 0.0125
    height: 0.1
    position: [0.2765, -0.3385, 0.15]
    yaw: 0.235
    on: table
    mass: 0.185
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj23
    shape: box
    size: [0.038, 0.033, 0.078]
    position: [0.447, 0.275, 0.139]
    yaw: 0.192
    on: table
    mass: 0.07
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj24
    shape: cylinder
    radius: 0.0155
    height: 0.081
    position: [0.4275, -0.3275, 0.1405]
    yaw: 1.807
    on: table
    mass: 0.145
    color: [0.55, 0.35, 0.75, 1]
  - name: obj25
    shape: box
    size: [0.041, 0.033, 0.111]
    position: [0.323, -0.291, 0.1555]
    yaw: 0.994
    on: table
    mass: 0.08
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj26
    shape: box
    size: [0.035, 0.042, 0.099]
    position: [0.465, -0.1025, 0.1495]
    yaw: -2.855
    on: table
    mass: 0.195
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj27
    shape: cylinder
    radius: 0.017
    height: 0.113
    position: [0.411, 0.1295, 0.1565]
    yaw: -2.717
    on: table
    mass: 0.065
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj28
    shape: box
    size: [0.038, 0.038, 0.107]
    position: [0.413, 0.22, 0.1535]
    yaw: -1.764
    on: table
    mass: 0.075
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj29
    shape: cylinder
    radius: 0.0135
    height: 0.072
    position: [0.392, -0.275, 0.136]
    yaw: -1.945
    on: table
    mass: 0.06
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj30
    shape: box
    size: [0.036, 0.033, 0.109]
    position: [0.3285, 0.2915, 0.1545]
    yaw: 1.771
    on: table
    mass: 0.16
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
goal:
  - (holding ?arm red)
