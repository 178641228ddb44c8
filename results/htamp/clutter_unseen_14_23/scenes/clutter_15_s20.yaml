name: clutter_15_s20
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 15 objects, side grasps only; seed 20."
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
    height: 0.108
    position: [0.385, 0.016, 0.154]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.013
    height: 0.086
    position: [0.424, 0.0665, 0.143]
    yaw: 0.909
    on: table
    mass: 0.145
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj02
    shape: cylinder
    radius: 0.0185
    height: 0.119
    position: [0.3595, 0.0795, 0.1595]
    yaw: 1.956
    on: table
    mass: 0.165
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj03
    shape: box
    size: [0.029, 0.039, 0.104]
    position: [0.32, 0.025, 0.152]
    yaw: 3.004
    on: table
    mass: 0.085
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj04
    shape: box
    size: [0.034, 0.032, 0.109]
    position: [0.347, -0.033, 0.1545]
    yaw: -2.232185307
    on: table
    mass: 0.16
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj05
    shape: cylinder
    radius: 0.018
    height: 0.108
    position: [0.4115, -0.049, 0.154]
    yaw: -1.185185307
    on: table
    mass: 0.055
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj06
    shape: box
    size: [0.039, 0.036, 0.092]
    position: [0.4485, 0.007, 0.146]
    yaw: -0.1381853072
    on: table
    mass: 0.055
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj07
    shape: box
    size: [0.029, 0.038, 0.062]
    position: [0.4365, 0.4145, 0.131]
    yaw: 3.11
    on: table
    mass: 0.065
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj08
    shape: cylinder
    radius: 0.0145
    height: 0.07
    position: [0.5085, -0.4335, 0.135]
    yaw: -2.794
    on: table
    mass: 0.085
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj09
    shape: box
    size: [0.029, 0.036, 0.063]
    position: [0.5205, 0.4235, 0.1315]
    yaw: 2.886
    on: table
    mass: 0.115
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj10
    shape: box
    size: [0.036, 0.026, 0.069]
    position: [0.4595, -0.4355, 0.1345]
    yaw: -1.127
    on: table
    mass: 0.15
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj11
    shape: box
    size: [0.032, 0.03, 0.085]
    position: [0.4705, -0.1535, 0.1425]
    yaw: -1.325
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj12
    shape: cylinder
    radius: 0.021
    height: 0.069
    position: [0.495, 0.078, 0.1345]
    yaw: -0.845
    on: table
    mass: 0.2
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj13
    shape: box
    size: [0.035, 0.034, 0.067]
    position: [0.358, -0.2715, 0.1335]
    yaw: -1.369
    on: table
    mass: 0.115
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj14
    shape: cylinder
    radius: 0.015
    height: 0.081
    position: [0.325, -0.325, 0.1405]
    yaw: 2.932
    on: table
    mass: 0.075
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj15
    shape: box
    size: [0.041, 0.036, 0.116]
    position: [0.4365, 0.2075, 0.158]
    yaw: -0.118
    on: table
    mass: 0.105
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
goal:
  - (holding ?arm red)
