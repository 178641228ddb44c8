name: clutter_25_s14
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 14."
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
    height: 0.104
    position: [0.409, 0.014, 0.152]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.017
    height: 0.109
    position: [0.468, 0.0365, 0.1545]
    yaw: 0.359
    on: table
    mass: 0.085
    color: [0.2, 0.45, 0.85, 1]
  - name: obj02
    shape: cylinder
    radius: 0.0165
    height: 0.105
    position: [0.4275, 0.071, 0.1525]
    yaw: 1.257
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj03
    shape: cylinder
    radius: 0.013
    height: 0.108
    position: [0.375, 0.066, 0.154]
    yaw: 2.155
    on: table
    mass: 0.07
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj04
    shape: cylinder
    radius: 0.0145
    height: 0.118
    position: [0.3455, 0.0195, 0.159]
    yaw: 3.052
    on: table
    mass: 0.07
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj05
    shape: cylinder
    radius: 0.013
    height: 0.097
    position: [0.3665, -0.0305, 0.1485]
    yaw: -2.333185307
    on: table
    mass: 0.09
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj06
    shape: cylinder
    radius: 0.0175
    height: 0.111
    position: [0.4175, -0.048, 0.1555]
    yaw: -1.436185307
    on: table
    mass: 0.18
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj07
    shape: cylinder
    radius: 0.0175
    height: 0.104
    position: [0.463, -0.0185, 0.152]
    yaw: -0.5381853072
    on: table
    mass: 0.185
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj08
    shape: box
    size: [0.031, 0.033, 0.063]
    position: [0.428, 0.442, 0.1315]
    yaw: 1.682
    on: table
    mass: 0.14
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj09
    shape: cylinder
    radius: 0.019
    height: 0.068
    position: [0.4855, -0.445, 0.134]
    yaw: 2.759
    on: table
    mass: 0.05
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj10
    shape: box
    size: [0.03, 0.037, 0.079]
    position: [0.497, 0.437, 0.1395]
    yaw: 2.782
    on: table
    mass: 0.12
    color: [0.95, 0.8, 0.15, 1]
  - name: obj11
    shape: cylinder
    radius: 0.017
    height: 0.072
    position: [0.4175, -0.451, 0.136]
    yaw: -1.945
    on: table
    mass: 0.135
    color: [0.45, 0.3, 0.2, 1]
  - name: obj12
    shape: box
    size: [0.041, 0.042, 0.12]
    position: [0.3565, 0.2835, 0.16]
    yaw: 2.837
    on: table
    mass: 0.07
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj13
    shape: box
    size: [0.037, 0.038, 0.074]
    position: [0.394, -0.1595, 0.137]
    yaw: 3.037
    on: table
    mass: 0.06
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj14
    shape: box
    size: [0.025, 0.04, 0.064]
    position: [0.4885, -0.3345, 0.132]
    yaw: 0.477
    on: table
    mass: 0.075
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj15
    shape: cylinder
    radius: 0.0135
    height: 0.109
    position: [0.4615, -0.0755, 0.1545]
    yaw: -0.466
    on: table
    mass: 0.15
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj16
    shape: cylinder
    radius: 0.02
    height: 0.101
    position: [0.5, 0.2925, 0.1505]
    yaw: -0.702
    on: table
    mass: 0.08
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj17
    shape: box
    size: [0.032, 0.039, 0.091]
    position: [0.273, -0.3025, 0.1455]
    yaw: -0.194
    on: table
    mass: 0.1
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj18
    shape: box
    size: [0.026, 0.026, 0.083]
    position: [0.379, -0.2675, 0.1415]
    yaw: -1.206
    on: table
    mass: 0.09
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj19
    shape: box
    size: [0.042, 0.038, 0.065]
    position: [0.487, 0.194, 0.1325]
    yaw: -1.975
    on: table
    mass: 0.075
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj20
    shape: box
    size: [0.032, 0.032, 0.094]
    position: [0.337, -0.2725, 0.147]
    yaw: -2.955
    on: table
    mass: 0.11
    color: [0.15, 0.65, 0.3, 1]
  - name: obj21
    shape: box
    size: [0.026, 0.031, 0.074]
    position: [0.3805, 0.21, 0.137]
    yaw: 1.265
    on: table
    mass: 0.115
    color: [0.6, 0.6, 0.6, 1]
  - name: obj22
    shape: cylinder
    radius: 0.0135
    height: 0.066
    position: [0.35, -0.2185, 0.133]
    yaw: -2.268
    on: table
    mass: 0.09
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj23
    shape: cylinder
    radius: 0.014
    height: 0.085
    position: [0.3425, -0.176, 0.1425]
    yaw: -1.014
    on: table
    mass: 0.1
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj24
    shape: box
    size: [0.033, 0.032, 0.064]
    position: [0.43, 0.143, 0.132]
    yaw: 1.785
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj25
    shape: box
    size: [0.037, 0.027, 0.078]
    position: [0.457, 0.26, 0.139]
    yaw: 0.21
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
goal:
  - (holding ?arm red)
