name: clutter_20_s5_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 5, variant 1."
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
    height: 0.105
    position: [0.416, 0.015, 0.1525]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0155
    height: 0.118
    position: [0.454, 0.0625, 0.159]
    yaw: 0.896
    on: table
    mass: 0.135
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj02
    shape: cylinder
    radius: 0.0165
    height: 0.116
    position: [0.394, 0.072, 0.158]
    yaw: 1.943
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj03
    shape: cylinder
    radius: 0.017
    height: 0.111
    position: [0.3505, 0.025, 0.1555]
    yaw: 2.99
    on: table
    mass: 0.09
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj04
    shape: box
    size: [0.029, 0.027, 0.103]
    position: [0.3775, -0.033, 0.1515]
    yaw: -2.246185307
    on: table
    mass: 0.11
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj05
    shape: box
    size: [0.03, 0.031, 0.095]
    position: [0.4385, -0.042, 0.1475]
    yaw: -1.199185307
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
  - name: obj06
    shape: cylinder
    radius: 0.0135
    height: 0.09
    position: [0.477, 0.0055, 0.145]
    yaw: -0.1511853072
    on: table
    mass: 0.17
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj07
    shape: box
    size: [0.039, 0.031, 0.079]
    position: [0.479, 0.435, 0.1395]
    yaw: -1.84
    on: table
    mass: 0.16
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj08
    shape: cylinder
    radius: 0.013
    height: 0.078
    position: [0.5105, -0.4125, 0.139]
    yaw: -1.979
    on: table
    mass: 0.095
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj09
    shape: box
    size: [0.034, 0.038, 0.067]
    position: [0.424, 0.4215, 0.1335]
    yaw: 0.472
    on: table
    mass: 0.08
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj10
    shape: box
    size: [0.033, 0.027, 0.063]
    position: [0.479, -0.4585, 0.1315]
    yaw: -2.974
    on: table
    mass: 0.1
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj11
    shape: box
    size: [0.032, 0.04, 0.073]
    position: [0.422, -0.248, 0.1365]
    yaw: 2.898
    on: table
    mass: 0.055
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj12
    shape: cylinder
    radius: 0.0205
    height: 0.079
    position: [0.426, 0.2705, 0.1395]
    yaw: 0.154
    on: table
    mass: 0.08
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj13
    shape: cylinder
    radius: 0.0185
    height: 0.083
    position: [0.3845, 0.32, 0.1415]
    yaw: -0.037
    on: table
    mass: 0.08
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj14
    shape: box
    size: [0.039, 0.026, 0.104]
    position: [0.26, 0.293, 0.152]
    yaw: -0.612
    on: table
    mass: 0.12
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj15
    shape: cylinder
    radius: 0.0185
    height: 0.084
    position: [0.3775, -0.2855, 0.142]
    yaw: -3.024
    on: table
    mass: 0.08
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj16
    shape: cylinder
    radius: 0.019
    height: 0.074
    position: [0.3725, -0.163, 0.137]
    yaw: -1.448
    on: table
    mass: 0.155
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj17
    shape: cylinder
    radius: 0.0185
    height: 0.114
    position: [0.2675, -0.255, 0.157]
    yaw: -0.984
    on: table
    mass: 0.165
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj18
    shape: box
    size: [0.041, 0.026, 0.065]
    position: [0.4565, 0.321, 0.1325]
    yaw: -2.476
    on: table
    mass: 0.135
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj19
    shape: box
    size: [0.039, 0.042, 0.119]
    position: [0.2505, 0.205, 0.1595]
    yaw: -2.911
    on: table
    mass: 0.19
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj20
    shape: cylinder
    radius: 0.0205
    height: 0.101
    position: [0.494, 0.284, 0.1505]
    yaw: 2.19
    on: table
    mass: 0.055
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
goal:
  - (holding ?arm red)
