name: clutter_15_s7
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 15 objects, side grasps only; seed 7."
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
    height: 0.106
    position: [0.387, 0.008, 0.153]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.037, 0.025, 0.093]
    position: [0.4455, 0.04, 0.1465]
    yaw: 0.503
    on: table
    mass: 0.135
    color: [0.2, 0.7, 0.75, 1]
  - name: obj02
    shape: cylinder
    radius: 0.017
    height: 0.096
    position: [0.3885, 0.074, 0.148]
    yaw: 1.55
    on: table
    mass: 0.185
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj03
    shape: box
    size: [0.029, 0.032, 0.096]
    position: [0.332, 0.0415, 0.148]
    yaw: 2.597
    on: table
    mass: 0.105
    color: [0.2, 0.7, 0.75, 1]
  - name: obj04
    shape: box
    size: [0.031, 0.03, 0.102]
    position: [0.3285, -0.024, 0.151]
    yaw: -2.639185307
    on: table
    mass: 0.095
    color: [0.9, 0.55, 0.2, 1]
  - name: obj05
    shape: box
    size: [0.033, 0.04, 0.088]
    position: [0.3855, -0.0615, 0.144]
    yaw: -1.591185307
    on: table
    mass: 0.2
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj06
    shape: box
    size: [0.031, 0.034, 0.089]
    position: [0.4425, -0.0255, 0.1445]
    yaw: -0.5441853072
    on: table
    mass: 0.1
    color: [0.6, 0.6, 0.6, 1]
  - name: obj07
    shape: box
    size: [0.026, 0.029, 0.063]
    position: [0.4325, 0.445, 0.1315]
    yaw: 2.334
    on: table
    mass: 0.095
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj08
    shape: cylinder
    radius: 0.014
    height: 0.078
    position: [0.501, -0.4505, 0.139]
    yaw: 0.849
    on: table
    mass: 0.19
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj09
    shape: cylinder
    radius: 0.0195
    height: 0.072
    position: [0.5075, 0.447, 0.136]
    yaw: 1.018
    on: table
    mass: 0.115
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj10
    shape: box
    size: [0.036, 0.04, 0.076]
    position: [0.4585, -0.4245, 0.138]
    yaw: 0.701
    on: table
    mass: 0.15
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj11
    shape: box
    size: [0.04, 0.026, 0.083]
    position: [0.429, 0.1635, 0.1415]
    yaw: -0.352
    on: table
    mass: 0.18
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj12
    shape: cylinder
    radius: 0.016
    height: 0.087
    position: [0.294, 0.1475, 0.1435]
    yaw: 2.434
    on: table
    mass: 0.195
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj13
    shape: box
    size: [0.025, 0.039, 0.104]
    position: [0.3395, 0.1695, 0.152]
    yaw: -2.449
    on: table
    mass: 0.17
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj14
    shape: box
    size: [0.033, 0.041, 0.091]
    position: [0.4685, -0.1075, 0.1455]
    yaw: -1.674
    on: table
    mass: 0.095
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj15
    shape: box
    size: [0.033, 0.029, 0.091]
    position: [0.4215, 0.29, 0.1455]
    yaw: 1.409
    on: table
    mass: 0.065
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
goal:
  - (holding ?arm red)
