name: clutter_25_s1_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 1, variant 1."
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
    height: 0.107
    position: [0.397, 0, 0.1535]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.032, 0.034, 0.105]
    position: [0.4525, 0.046, 0.1525]
    yaw: 0.695
    on: table
    mass: 0.12
    color: [0.95, 0.8, 0.15, 1]
  - name: obj02
    shape: cylinder
    radius: 0.016
    height: 0.116
    position: [0.3955, 0.0685, 0.158]
    yaw: 1.592
    on: table
    mass: 0.1
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj03
    shape: cylinder
    radius: 0.014
    height: 0.088
    position: [0.342, 0.042, 0.144]
    yaw: 2.49
    on: table
    mass: 0.11
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj04
    shape: box
    size: [0.031, 0.031, 0.102]
    position: [0.331, -0.0165, 0.151]
    yaw: -2.896185307
    on: table
    mass: 0.12
    color: [0.6, 0.6, 0.6, 1]
  - name: obj05
    shape: box
    size: [0.026, 0.03, 0.109]
    position: [0.368, -0.0635, 0.1545]
    yaw: -1.998185307
    on: table
    mass: 0.085
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj06
    shape: box
    size: [0.031, 0.026, 0.111]
    position: [0.427, -0.059, 0.1555]
    yaw: -1.100185307
    on: table
    mass: 0.085
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj07
    shape: box
    size: [0.026, 0.029, 0.087]
    position: [0.4605, -0.013, 0.1435]
    yaw: -0.2031853072
    on: table
    mass: 0.115
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj08
    shape: box
    size: [0.026, 0.033, 0.069]
    position: [0.5165, 0.438, 0.1345]
    yaw: 1.27
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj09
    shape: box
    size: [0.039, 0.04, 0.069]
    position: [0.4315, -0.449, 0.1345]
    yaw: -1.304
    on: table
    mass: 0.09
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj10
    shape: cylinder
    radius: 0.018
    height: 0.064
    position: [0.435, 0.4285, 0.132]
    yaw: 2.403
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj11
    shape: cylinder
    radius: 0.017
    height: 0.077
    position: [0.4835, -0.413, 0.1385]
    yaw: -2.163
    on: table
    mass: 0.075
    color: [0.2, 0.45, 0.85, 1]
    features: [light]
  - name: obj12
    shape: cylinder
    radius: 0.0165
    height: 0.07
    position: [0.3695, 0.146, 0.135]
    yaw: -1.541
    on: table
    mass: 0.18
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj13
    shape: cylinder
    radius: 0.0125
    height: 0.067
    position: [0.267, -0.1295, 0.1335]
    yaw: -1.221
    on: table
    mass: 0.11
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj14
    shape: cylinder
    radius: 0.021
    height: 0.081
    position: [0.3725, -0.3375, 0.1405]
    yaw: 2.052
    on: table
    mass: 0.155
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj15
    shape: cylinder
    radius: 0.0195
    height: 0.081
    position: [0.4495, -0.232, 0.1405]
    yaw: -1.467
    on: table
    mass: 0.195
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj16
    shape: box
    size: [0.036, 0.027, 0.07]
    position: [0.378, 0.2425, 0.135]
    yaw: 2.281
    on: table
    mass: 0.15
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj17
    shape: box
    size: [0.031, 0.029, 0.076]
    position: [0.4235, -0.293, 0.138]
    yaw: 1.801
    on: table
    mass: 0.1
    color: [0.55, 0.35, 0.75, 1]
  - name: obj18
    shape: box
    size: [0.025, 0.038, 0.083]
    position: [0.4485, -0.151, 0.1415]
    yaw: -0.462
    on: table
    mass: 0.145
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj19
    shape: cylinder
    radius: 0.0185
    height: 0.072
    position: [0.2815, 0.2945, 0.136]
    yaw: -1.819
    on: table
    mass: 0.145
    color: [0.9, 0.55, 0.2, 1]
  - name: obj20
    shape: box
    size: [0.027, 0.025, 0.088]
    position: [0.258, 0.258, 0.144]
    yaw: -0.278
    on: table
    mass: 0.19
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj21
    shape: cylinder
    radius: 0.019
    height: 0.093
    position: [0.454, 0.17, 0.1465]
    yaw: -1.024
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj22
    shape: cylinder
    radius: 0.0155
    height: 0.111
    position: [0.328, 0.3225, 0.1555]
    yaw: 1.186
    on: table
    mass: 0.055
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj23
    shape: cylinder
    radius: 0.0155
    height: 0.077
    position: [0.462, 0.328, 0.1385]
    yaw: 1.13
    on: table
    mass: 0.145
    color: [0.15, 0.65, 0.3, 1]
  - name: obj24
    shape: box
    size: [0.041, 0.031, 0.1]
    position: [0.4575, 0.2505, 0.15]
    yaw: -1.686
    on: table
    mass: 0.08
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj25
    shape: box
    size: [0.028, 0.033, 0.077]
    position: [0.3315, 0.211, 0.1385]
    yaw: -1.803
    on: table
    mass: 0.17
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
goal:
  - (holding ?arm red)
