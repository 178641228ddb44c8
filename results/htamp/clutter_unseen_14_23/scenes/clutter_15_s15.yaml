name: clutter_15_s15_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 15 objects, side grasps only; seed 15, variant 1."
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
    height: 0.104
    position: [0.38, 0.025, 0.152]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0185
    height: 0.108
    position: [0.4365, 0.0665, 0.154]
    yaw: 0.632
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
  - name: obj02
    shape: cylinder
    radius: 0.0195
    height: 0.112
    position: [0.3725, 0.0955, 0.156]
    yaw: 1.679
    on: table
    mass: 0.125
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj03
    shape: box
    size: [0.035, 0.038, 0.092]
    position: [0.3175, 0.0525, 0.146]
    yaw: 2.726
    on: table
    mass: 0.15
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj04
    shape: box
    size: [0.026, 0.039, 0.085]
    position: [0.325, -0.015, 0.1425]
    yaw: -2.509185307
    on: table
    mass: 0.075
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj05
    shape: cylinder
    radius: 0.013
    height: 0.113
    position: [0.387, -0.04, 0.1565]
    yaw: -1.462185307
    on: table
    mass: 0.115
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj06
    shape: cylinder
    radius: 0.0195
    height: 0.118
    position: [0.447, -0.0045, 0.159]
    yaw: -0.4151853072
    on: table
    mass: 0.145
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj07
    shape: cylinder
    radius: 0.0155
    height: 0.073
    position: [0.489, 0.4355, 0.1365]
    yaw: 1.916
    on: table
    mass: 0.12
    color: [0.45, 0.3, 0.2, 1]
  - name: obj08
    shape: box
    size: [0.028, 0.038, 0.078]
    position: [0.4915, -0.434, 0.139]
    yaw: -1.491
    on: table
    mass: 0.16
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj09
    shape: box
    size: [0.028, 0.041, 0.073]
    position: [0.4245, 0.44, 0.1365]
    yaw: 3.005
    on: table
    mass: 0.145
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj10
    shape: box
    size: [0.028, 0.034, 0.067]
    position: [0.4305, -0.451, 0.1335]
    yaw: -1.489
    on: table
    mass: 0.15
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj11
    shape: box
    size: [0.029, 0.039, 0.077]
    position: [0.4865, -0.049, 0.1385]
    yaw: -0.754
    on: table
    mass: 0.12
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj12
    shape: box
    size: [0.031, 0.038, 0.073]
    position: [0.442, -0.0885, 0.1365]
    yaw: 0.708
    on: table
    mass: 0.12
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj13
    shape: box
    size: [0.03, 0.032, 0.079]
    position: [0.4425, 0.2785, 0.1395]
    yaw: -2.678
    on: table
    mass: 0.07
    color: [0.2, 0.45, 0.85, 1]
    features: [light]
  - name: obj14
    shape: box
    size: [0.032, 0.03, 0.11]
    position: [0.249, -0.3005, 0.155]
    yaw: 0.949
    on: table
    mass: 0.125
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj15
    shape: box
    size: [0.027, 0.027, 0.081]
    position: [0.4385, -0.1915, 0.1405]
    yaw: 0.1
    on: table
    mass: 0.055
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
goal:
  - (holding ?arm red)
