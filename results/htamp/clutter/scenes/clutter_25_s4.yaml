name: clutter_25_s4_v5
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 4, variant 5."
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
    position: [0.397, 0.009, 0.1535]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.028, 0.027, 0.112]
    position: [0.4625, 0.034, 0.156]
    yaw: 0.362
    on: table
    mass: 0.185
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj02
    shape: cylinder
    radius: 0.013
    height: 0.118
    position: [0.419, 0.077, 0.159]
    yaw: 1.26
    on: table
    mass: 0.11
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj03
    shape: cylinder
    radius: 0.017
    height: 0.104
    position: [0.358, 0.068, 0.152]
    yaw: 2.157
    on: table
    mass: 0.05
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj04
    shape: box
    size: [0.027, 0.03, 0.11]
    position: [0.324, 0.0155, 0.155]
    yaw: 3.055
    on: table
    mass: 0.12
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj05
    shape: box
    size: [0.03, 0.027, 0.111]
    position: [0.349, -0.0415, 0.1555]
    yaw: -2.331185307
    on: table
    mass: 0.195
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj06
    shape: box
    size: [0.032, 0.031, 0.104]
    position: [0.4065, -0.0595, 0.152]
    yaw: -1.433185307
    on: table
    mass: 0.115
    color: [0.55, 0.35, 0.75, 1]
  - name: obj07
    shape: box
    size: [0.033, 0.031, 0.103]
    position: [0.4615, -0.029, 0.1515]
    yaw: -0.5351853072
    on: table
    mass: 0.115
    color: [0.15, 0.65, 0.3, 1]
  - name: obj08
    shape: box
    size: [0.035, 0.029, 0.069]
    position: [0.5135, 0.426, 0.1345]
    yaw: 0.218
    on: table
    mass: 0.07
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj09
    shape: box
    size: [0.03, 0.036, 0.064]
    position: [0.4455, -0.4195, 0.132]
    yaw: -2.688
    on: table
    mass: 0.185
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.019
    height: 0.069
    position: [0.4415, 0.452, 0.1345]
    yaw: -3.05
    on: table
    mass: 0.145
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj11
    shape: box
    size: [0.042, 0.038, 0.07]
    position: [0.4975, -0.416, 0.135]
    yaw: 0.053
    on: table
    mass: 0.1
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj12
    shape: cylinder
    radius: 0.0185
    height: 0.082
    position: [0.3335, 0.2635, 0.141]
    yaw: 0.615
    on: table
    mass: 0.195
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj13
    shape: cylinder
    radius: 0.0135
    height: 0.109
    position: [0.3415, -0.182, 0.1545]
    yaw: -2.105
    on: table
    mass: 0.12
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj14
    shape: box
    size: [0.03, 0.04, 0.111]
    position: [0.406, -0.134, 0.1555]
    yaw: 1.125
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj15
    shape: cylinder
    radius: 0.014
    height: 0.118
    position: [0.424, 0.312, 0.159]
    yaw: 1.823
    on: table
    mass: 0.08
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj16
    shape: cylinder
    radius: 0.02
    height: 0.119
    position: [0.386, 0.26, 0.1595]
    yaw: -1.173
    on: table
    mass: 0.075
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj17
    shape: cylinder
    radius: 0.0135
    height: 0.064
    position: [0.311, -0.3045, 0.132]
    yaw: -0.493
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj18
    shape: box
    size: [0.034, 0.035, 0.081]
    position: [0.4705, 0.103, 0.1405]
    yaw: -1.883
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj19
    shape: box
    size: [0.027, 0.038, 0.101]
    position: [0.4905, 0.3195, 0.1505]
    yaw: -0.941
    on: table
    mass: 0.155
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj20
    shape: cylinder
    radius: 0.0185
    height: 0.11
    position: [0.489, -0.206, 0.155]
    yaw: 0.798
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj21
    shape: box
    size: [0.038, 0.031, 0.068]
    position: [0.257, 0.3325, 0.134]
    yaw: 0.39
    on: table
    mass: 0.135
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj22
    shape: cylinder
    radius: 0.016
    height: 0.101
    position: [0.4755, -0.3005, 0.1505]
    yaw: 0.666
    on: table
    mass: 0.12
    color: [0.6, 0.6, 0.6, 1]
  - name: obj23
    shape: box
    size: [0.025, 0.033, 0.116]
    position: [0.324, 0.3305, 0.158]
    yaw: -1.273
    on: table
    mass: 0.15
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj24
    shape: box
    size: [0.029, 0.036, 0.098]
    position: [0.4035, -0.334, 0.149]
    yaw: -1.941
    on: table
    mass: 0.06
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj25
    shape: box
    size: [0.029, 0.038, 0.082]
    position: [0.2915, -0.25, 0.141]
    yaw: 0.148
    on: table
    mass: 0.075
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
goal:
  - (holding ?arm red)
