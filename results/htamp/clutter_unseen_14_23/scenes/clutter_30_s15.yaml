name: clutter_30_s15_v21
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 15, variant 21."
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
    height: 0.109
    position: [0.404, -0.013, 0.1545]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.029, 0.027, 0.118]
    position: [0.4755, 0.008, 0.159]
    yaw: 0.284
    on: table
    mass: 0.085
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj02
    shape: cylinder
    radius: 0.0155
    height: 0.093
    position: [0.4335, 0.0585, 0.1465]
    yaw: 1.182
    on: table
    mass: 0.055
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj03
    shape: box
    size: [0.032, 0.032, 0.085]
    position: [0.368, 0.0515, 0.1425]
    yaw: 2.079
    on: table
    mass: 0.105
    color: [0.95, 0.8, 0.15, 1]
  - name: obj04
    shape: box
    size: [0.033, 0.027, 0.112]
    position: [0.332, -0.001, 0.156]
    yaw: 2.977
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj05
    shape: box
    size: [0.032, 0.033, 0.101]
    position: [0.348, -0.0635, 0.1505]
    yaw: -2.409185307
    on: table
    mass: 0.07
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj06
    shape: box
    size: [0.026, 0.036, 0.099]
    position: [0.4085, -0.0855, 0.1495]
    yaw: -1.511185307
    on: table
    mass: 0.055
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj07
    shape: box
    size: [0.03, 0.032, 0.119]
    position: [0.462, -0.054, 0.1595]
    yaw: -0.6131853072
    on: table
    mass: 0.185
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj08
    shape: cylinder
    radius: 0.0145
    height: 0.067
    position: [0.475, 0.4175, 0.1335]
    yaw: -0.401
    on: table
    mass: 0.14
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj09
    shape: box
    size: [0.026, 0.032, 0.062]
    position: [0.419, -0.4195, 0.131]
    yaw: 0.228
    on: table
    mass: 0.1
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj10
    shape: box
    size: [0.032, 0.034, 0.077]
    position: [0.512, 0.4475, 0.1385]
    yaw: 1.941
    on: table
    mass: 0.065
    color: [0.6, 0.6, 0.6, 1]
    features: [light]
  - name: obj11
    shape: cylinder
    radius: 0.0155
    height: 0.073
    position: [0.49, -0.4235, 0.1365]
    yaw: 0.671
    on: table
    mass: 0.195
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj12
    shape: box
    size: [0.036, 0.037, 0.06]
    position: [0.434, 0.4405, 0.13]
    yaw: 0.858
    on: table
    mass: 0.18
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj13
    shape: box
    size: [0.034, 0.03, 0.067]
    position: [0.456, -0.4515, 0.1335]
    yaw: 0.794
    on: table
    mass: 0.18
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj14
    shape: cylinder
    radius: 0.0145
    height: 0.086
    position: [0.343, -0.293, 0.143]
    yaw: 1.945
    on: table
    mass: 0.095
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj15
    shape: box
    size: [0.037, 0.03, 0.092]
    position: [0.268, -0.2945, 0.146]
    yaw: 2.598
    on: table
    mass: 0.09
    color: [0.95, 0.8, 0.15, 1]
  - name: obj16
    shape: box
    size: [0.03, 0.027, 0.079]
    position: [0.4295, -0.2925, 0.1395]
    yaw: 2.43
    on: table
    mass: 0.06
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj17
    shape: box
    size: [0.032, 0.027, 0.064]
    position: [0.317, -0.2285, 0.132]
    yaw: -1.548
    on: table
    mass: 0.095
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj18
    shape: box
    size: [0.032, 0.032, 0.102]
    position: [0.4825, 0.27, 0.151]
    yaw: -2.385
    on: table
    mass: 0.07
    color: [0.6, 0.6, 0.6, 1]
    features: [light]
  - name: obj19
    shape: box
    size: [0.031, 0.027, 0.095]
    position: [0.454, 0.3185, 0.1475]
    yaw: -0.472
    on: table
    mass: 0.15
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj20
    shape: cylinder
    radius: 0.016
    height: 0.095
    position: [0.3975, 0.1465, 0.1475]
    yaw: -1.882
    on: table
    mass: 0.105
    color: [0.15, 0.65, 0.3, 1]
  - name: obj21
    shape: box
    size: [0.039, 0.025, 0.099]
    position: [0.4925, -0.2805, 0.1495]
    yaw: -2.829
    on: table
    mass: 0.115
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj22
    shape: box
    size: [0.032, 0.039, 0.077]
    position: [0.4355, -0.1325, 0.1385]
    yaw: -2.17
    on: table
    mass: 0.135
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj23
    shape: cylinder
    radius: 0.013
    height: 0.079
    position: [0.4865, 0.151, 0.1395]
    yaw: 1.767
    on: table
    mass: 0.145
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj24
    shape: cylinder
    radius: 0.0135
    height: 0.078
    position: [0.3755, -0.177, 0.139]
    yaw: -1.674
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj25
    shape: cylinder
    radius: 0.0155
    height: 0.073
    position: [0.4815, 0.2115, 0.1365]
    yaw: -0.231
    on: table
    mass: 0.195
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj26
    shape: box
    size: [0.038, 0.041, 0.077]
    position: [0.3935, -0.243, 0.1385]
    yaw: 2.004
    on: table
    mass: 0.12
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj27
    shape: cylinder
    radius: 0.0145
    height: 0.084
    position: [0.361, -0.329, 0.142]
    yaw: 2.396
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj28
    shape: box
    size: [0.038, 0.026, 0.111]
    position: [0.3435, 0.239, 0.1555]
    yaw: 1.906
    on: table
    mass: 0.105
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj29
    shape: box
    size: [0.031, 0.037, 0.11]
    position: [0.482, 0.0655, 0.155]
    yaw: 2.631
    on: table
    mass: 0.05
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj30
    shape: cylinder
    radius: 0.0205
    height: 0.107
    position: [0.289, 0.305, 0.1535]
    yaw: 2.643
    on: table
    mass: 0.11
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
goal:
  - (holding ?arm red)
