name: clutter_25_s9_v2
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 9, variant 2."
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
    radius: 0.019
    height: 0.109
    position: [0.416, -0.012, 0.1545]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0155
    height: 0.104
    position: [0.4765, 0.0295, 0.152]
    yaw: 0.603
    on: table
    mass: 0.095
    color: [0.45, 0.3, 0.2, 1]
  - name: obj02
    shape: cylinder
    radius: 0.0155
    height: 0.101
    position: [0.421, 0.061, 0.1505]
    yaw: 1.5
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj03
    shape: box
    size: [0.03, 0.026, 0.092]
    position: [0.363, 0.037, 0.146]
    yaw: 2.398
    on: table
    mass: 0.165
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj04
    shape: box
    size: [0.029, 0.034, 0.11]
    position: [0.348, -0.0225, 0.155]
    yaw: -2.988185307
    on: table
    mass: 0.18
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj05
    shape: box
    size: [0.026, 0.026, 0.111]
    position: [0.3815, -0.0725, 0.1555]
    yaw: -2.090185307
    on: table
    mass: 0.155
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj06
    shape: cylinder
    radius: 0.0165
    height: 0.099
    position: [0.4415, -0.0765, 0.1495]
    yaw: -1.192185307
    on: table
    mass: 0.18
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj07
    shape: cylinder
    radius: 0.016
    height: 0.105
    position: [0.483, -0.0325, 0.1525]
    yaw: -0.2951853072
    on: table
    mass: 0.145
    color: [0.95, 0.8, 0.15, 1]
  - name: obj08
    shape: box
    size: [0.029, 0.03, 0.077]
    position: [0.44, 0.4235, 0.1385]
    yaw: 0.275
    on: table
    mass: 0.135
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj09
    shape: cylinder
    radius: 0.0155
    height: 0.068
    position: [0.4745, -0.4215, 0.134]
    yaw: -0.504
    on: table
    mass: 0.195
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj10
    shape: box
    size: [0.034, 0.028, 0.069]
    position: [0.5125, 0.433, 0.1345]
    yaw: 0.96
    on: table
    mass: 0.17
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj11
    shape: cylinder
    radius: 0.02
    height: 0.062
    position: [0.427, -0.4365, 0.131]
    yaw: -2.621
    on: table
    mass: 0.17
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj12
    shape: box
    size: [0.038, 0.029, 0.081]
    position: [0.455, -0.1525, 0.1405]
    yaw: -2.308
    on: table
    mass: 0.2
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj13
    shape: cylinder
    radius: 0.0135
    height: 0.102
    position: [0.475, 0.242, 0.151]
    yaw: 1.291
    on: table
    mass: 0.07
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj14
    shape: cylinder
    radius: 0.0205
    height: 0.098
    position: [0.484, 0.1555, 0.149]
    yaw: -1.408
    on: table
    mass: 0.08
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj15
    shape: cylinder
    radius: 0.019
    height: 0.101
    position: [0.367, -0.319, 0.1505]
    yaw: -0.737
    on: table
    mass: 0.15
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj16
    shape: box
    size: [0.026, 0.028, 0.089]
    position: [0.279, 0.334, 0.1445]
    yaw: 2.218
    on: table
    mass: 0.135
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj17
    shape: box
    size: [0.033, 0.028, 0.1]
    position: [0.3995, 0.3185, 0.15]
    yaw: -2.47
    on: table
    mass: 0.19
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj18
    shape: box
    size: [0.031, 0.031, 0.119]
    position: [0.339, 0.3275, 0.1595]
    yaw: -0.08
    on: table
    mass: 0.18
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj19
    shape: cylinder
    radius: 0.0155
    height: 0.066
    position: [0.4615, -0.2545, 0.133]
    yaw: -2.251
    on: table
    mass: 0.085
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj20
    shape: cylinder
    radius: 0.016
    height: 0.087
    position: [0.4425, 0.1075, 0.1435]
    yaw: 1.266
    on: table
    mass: 0.14
    color: [0.15, 0.65, 0.3, 1]
  - name: obj21
    shape: box
    size: [0.038, 0.026, 0.063]
    position: [0.494, 0.2005, 0.1315]
    yaw: 0.038
    on: table
    mass: 0.175
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj22
    shape: cylinder
    radius: 0.0125
    height: 0.094
    position: [0.407, -0.179, 0.147]
    yaw: 0.025
    on: table
    mass: 0.055
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj23
    shape: cylinder
    radius: 0.0135
    height: 0.073
    position: [0.429, 0.2075, 0.1365]
    yaw: 0.939
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj24
    shape: cylinder
    radius: 0.0145
    height: 0.084
    position: [0.349, 0.18, 0.142]
    yaw: 2.025
    on: table
    mass: 0.155
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj25
    shape: cylinder
    radius: 0.02
    height: 0.067
    position: [0.365, 0.2475, 0.1335]
    yaw: -0.344
    on: table
    mass: 0.055
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
goal:
  - (holding ?arm red)
