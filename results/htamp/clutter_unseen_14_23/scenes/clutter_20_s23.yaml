name: clutter_20_s23_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 23, variant 1."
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
    height: 0.105
    position: [0.417, -0.018, 0.1525]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.034, 0.036, 0.097]
    position: [0.4675, 0.026, 0.1485]
    yaw: 0.716
    on: table
    mass: 0.175
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj02
    shape: box
    size: [0.027, 0.039, 0.095]
    position: [0.404, 0.0495, 0.1475]
    yaw: 1.764
    on: table
    mass: 0.12
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj03
    shape: cylinder
    radius: 0.0125
    height: 0.094
    position: [0.355, 0.0035, 0.147]
    yaw: 2.811
    on: table
    mass: 0.14
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj04
    shape: box
    size: [0.037, 0.03, 0.093]
    position: [0.363, -0.065, 0.1465]
    yaw: -2.425185307
    on: table
    mass: 0.16
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj05
    shape: box
    size: [0.031, 0.035, 0.108]
    position: [0.43, -0.0845, 0.154]
    yaw: -1.378185307
    on: table
    mass: 0.135
    color: [0.15, 0.65, 0.3, 1]
  - name: obj06
    shape: box
    size: [0.04, 0.031, 0.099]
    position: [0.4815, -0.04, 0.1495]
    yaw: -0.3311853072
    on: table
    mass: 0.135
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj07
    shape: cylinder
    radius: 0.0155
    height: 0.073
    position: [0.4325, 0.415, 0.1365]
    yaw: -2.497
    on: table
    mass: 0.1
    color: [0.95, 0.8, 0.15, 1]
  - name: obj08
    shape: cylinder
    radius: 0.016
    height: 0.071
    position: [0.5205, -0.4575, 0.1355]
    yaw: 0.652
    on: table
    mass: 0.06
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj09
    shape: cylinder
    radius: 0.0185
    height: 0.077
    position: [0.4895, 0.4495, 0.1385]
    yaw: 2.885
    on: table
    mass: 0.145
    color: [0.95, 0.8, 0.15, 1]
  - name: obj10
    shape: box
    size: [0.028, 0.036, 0.079]
    position: [0.43, -0.435, 0.1395]
    yaw: 2.545
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj11
    shape: cylinder
    radius: 0.0155
    height: 0.1
    position: [0.371, -0.298, 0.15]
    yaw: -2.419
    on: table
    mass: 0.065
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj12
    shape: cylinder
    radius: 0.0185
    height: 0.095
    position: [0.4615, -0.333, 0.1475]
    yaw: -3.013
    on: table
    mass: 0.07
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj13
    shape: cylinder
    radius: 0.0145
    height: 0.103
    position: [0.244, 0.306, 0.1515]
    yaw: 1.785
    on: table
    mass: 0.125
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj14
    shape: cylinder
    radius: 0.0195
    height: 0.105
    position: [0.373, 0.3085, 0.1525]
    yaw: 2.732
    on: table
    mass: 0.14
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj15
    shape: cylinder
    radius: 0.021
    height: 0.113
    position: [0.491, -0.213, 0.1565]
    yaw: 1.823
    on: table
    mass: 0.095
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj16
    shape: cylinder
    radius: 0.014
    height: 0.119
    position: [0.499, 0.212, 0.1595]
    yaw: -2.655
    on: table
    mass: 0.06
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj17
    shape: box
    size: [0.038, 0.038, 0.112]
    position: [0.2785, 0.1425, 0.156]
    yaw: 1.526
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj18
    shape: box
    size: [0.029, 0.035, 0.08]
    position: [0.4035, -0.2275, 0.14]
    yaw: 2.621
    on: table
    mass: 0.185
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj19
    shape: cylinder
    radius: 0.0185
    height: 0.065
    position: [0.4605, 0.325, 0.1325]
    yaw: 2.556
    on: table
    mass: 0.06
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj20
    shape: box
    size: [0.037, 0.026, 0.111]
    position: [0.451, -0.2795, 0.1555]
    yaw: 0.197
    on: table
    mass: 0.19
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
