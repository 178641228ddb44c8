name: clutter_25_s15_v2
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 15, variant 2."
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
    height: 0.102
    position: [0.41, -0.012, 0.151]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.029, 0.036, 0.085]
    position: [0.4755, 0.012, 0.1425]
    yaw: 0.355
    on: table
    mass: 0.155
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj02
    shape: cylinder
    radius: 0.0135
    height: 0.114
    position: [0.431, 0.052, 0.157]
    yaw: 1.252
    on: table
    mass: 0.05
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj03
    shape: box
    size: [0.029, 0.034, 0.096]
    position: [0.371, 0.0475, 0.148]
    yaw: 2.15
    on: table
    mass: 0.105
    color: [0.45, 0.3, 0.2, 1]
  - name: obj04
    shape: box
    size: [0.026, 0.028, 0.086]
    position: [0.338, -0.005, 0.143]
    yaw: 3.048
    on: table
    mass: 0.13
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj05
    shape: cylinder
    radius: 0.018
    height: 0.116
    position: [0.359, -0.065, 0.158]
    yaw: -2.338185307
    on: table
    mass: 0.2
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj06
    shape: cylinder
    radius: 0.0165
    height: 0.087
    position: [0.4195, -0.084, 0.1435]
    yaw: -1.440185307
    on: table
    mass: 0.165
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj07
    shape: box
    size: [0.032, 0.027, 0.109]
    position: [0.474, -0.0505, 0.1545]
    yaw: -0.5431853072
    on: table
    mass: 0.105
    color: [0.15, 0.65, 0.3, 1]
  - name: obj08
    shape: cylinder
    radius: 0.014
    height: 0.069
    position: [0.51, 0.4325, 0.1345]
    yaw: 0.137
    on: table
    mass: 0.16
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj09
    shape: box
    size: [0.038, 0.036, 0.061]
    position: [0.461, -0.438, 0.1305]
    yaw: -0.644
    on: table
    mass: 0.135
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj10
    shape: box
    size: [0.042, 0.031, 0.065]
    position: [0.4295, 0.4395, 0.1325]
    yaw: 0.449
    on: table
    mass: 0.065
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj11
    shape: box
    size: [0.036, 0.031, 0.063]
    position: [0.5195, -0.45, 0.1315]
    yaw: 1.46
    on: table
    mass: 0.105
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj12
    shape: box
    size: [0.026, 0.026, 0.115]
    position: [0.3535, -0.2335, 0.1575]
    yaw: -2.902
    on: table
    mass: 0.12
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj13
    shape: box
    size: [0.041, 0.033, 0.061]
    position: [0.3665, -0.1685, 0.1305]
    yaw: 1.276
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj14
    shape: box
    size: [0.037, 0.025, 0.12]
    position: [0.309, -0.267, 0.16]
    yaw: -0.1
    on: table
    mass: 0.15
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj15
    shape: box
    size: [0.029, 0.025, 0.105]
    position: [0.404, 0.233, 0.1525]
    yaw: 1.441
    on: table
    mass: 0.1
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj16
    shape: box
    size: [0.026, 0.032, 0.098]
    position: [0.4215, -0.342, 0.149]
    yaw: -1.345
    on: table
    mass: 0.055
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj17
    shape: box
    size: [0.025, 0.032, 0.067]
    position: [0.4715, 0.1885, 0.1335]
    yaw: -2.088
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj18
    shape: cylinder
    radius: 0.017
    height: 0.1
    position: [0.4705, -0.13, 0.15]
    yaw: -0.774
    on: table
    mass: 0.11
    color: [0.55, 0.35, 0.75, 1]
  - name: obj19
    shape: box
    size: [0.025, 0.033, 0.076]
    position: [0.3345, 0.2935, 0.138]
    yaw: -2.09
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
  - name: obj20
    shape: box
    size: [0.029, 0.031, 0.114]
    position: [0.448, -0.2125, 0.157]
    yaw: -1.74
    on: table
    mass: 0.065
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj21
    shape: box
    size: [0.039, 0.035, 0.085]
    position: [0.4415, 0.1445, 0.1425]
    yaw: 1.327
    on: table
    mass: 0.19
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj22
    shape: box
    size: [0.03, 0.041, 0.068]
    position: [0.4645, 0.3165, 0.134]
    yaw: 1.794
    on: table
    mass: 0.2
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj23
    shape: cylinder
    radius: 0.015
    height: 0.062
    position: [0.4885, -0.219, 0.131]
    yaw: 0.587
    on: table
    mass: 0.11
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj24
    shape: cylinder
    radius: 0.0165
    height: 0.113
    position: [0.414, 0.302, 0.1565]
    yaw: 3.043
    on: table
    mass: 0.07
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj25
    shape: box
    size: [0.03, 0.039, 0.071]
    position: [0.38, -0.2925, 0.1355]
    yaw: 0.193
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
