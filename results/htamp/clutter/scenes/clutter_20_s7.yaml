name: clutter_20_s7
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 7."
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
    height: 0.107
    position: [0.387, 0.015, 0.1535]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.016
    height: 0.106
    position: [0.4435, 0.055, 0.153]
    yaw: 0.617
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
  - name: obj02
    shape: box
    size: [0.028, 0.036, 0.108]
    position: [0.3805, 0.086, 0.154]
    yaw: 1.664
    on: table
    mass: 0.06
    color: [0.2, 0.45, 0.85, 1]
    features: [light]
  - name: obj03
    shape: cylinder
    radius: 0.019
    height: 0.086
    position: [0.32, 0.046, 0.143]
    yaw: 2.711
    on: table
    mass: 0.125
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj04
    shape: cylinder
    radius: 0.0125
    height: 0.106
    position: [0.332, -0.024, 0.153]
    yaw: -2.524185307
    on: table
    mass: 0.195
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj05
    shape: box
    size: [0.026, 0.035, 0.099]
    position: [0.393, -0.0485, 0.1495]
    yaw: -1.477185307
    on: table
    mass: 0.17
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj06
    shape: box
    size: [0.027, 0.032, 0.11]
    position: [0.445, -0.0115, 0.155]
    yaw: -0.4301853072
    on: table
    mass: 0.07
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj07
    shape: box
    size: [0.032, 0.03, 0.062]
    position: [0.503, 0.42, 0.131]
    yaw: -0.71
    on: table
    mass: 0.19
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj08
    shape: cylinder
    radius: 0.0185
    height: 0.061
    position: [0.491, -0.4275, 0.1305]
    yaw: 2.105
    on: table
    mass: 0.06
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj09
    shape: box
    size: [0.028, 0.027, 0.079]
    position: [0.456, 0.4375, 0.1395]
    yaw: 0.341
    on: table
    mass: 0.195
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj10
    shape: box
    size: [0.028, 0.03, 0.06]
    position: [0.4305, -0.45, 0.13]
    yaw: -1.034
    on: table
    mass: 0.11
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj11
    shape: cylinder
    radius: 0.016
    height: 0.113
    position: [0.496, 0.34, 0.1565]
    yaw: 2.628
    on: table
    mass: 0.075
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj12
    shape: cylinder
    radius: 0.015
    height: 0.102
    position: [0.4435, 0.1615, 0.151]
    yaw: 1.075
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj13
    shape: cylinder
    radius: 0.0205
    height: 0.085
    position: [0.263, -0.207, 0.1425]
    yaw: 1.843
    on: table
    mass: 0.17
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj14
    shape: cylinder
    radius: 0.02
    height: 0.071
    position: [0.311, -0.266, 0.1355]
    yaw: -0.003
    on: table
    mass: 0.17
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj15
    shape: box
    size: [0.036, 0.036, 0.101]
    position: [0.478, -0.33, 0.1505]
    yaw: 0.151
    on: table
    mass: 0.17
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj16
    shape: box
    size: [0.042, 0.028, 0.119]
    position: [0.4455, -0.21, 0.1595]
    yaw: -1.28
    on: table
    mass: 0.16
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj17
    shape: cylinder
    radius: 0.02
    height: 0.115
    position: [0.3105, -0.1515, 0.1575]
    yaw: 0.549
    on: table
    mass: 0.125
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj18
    shape: box
    size: [0.028, 0.03, 0.092]
    position: [0.3145, -0.3325, 0.146]
    yaw: -3.122
    on: table
    mass: 0.095
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj19
    shape: box
    size: [0.037, 0.038, 0.114]
    position: [0.484, -0.146, 0.157]
    yaw: -2.149
    on: table
    mass: 0.055
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj20
    shape: box
    size: [0.04, 0.038, 0.064]
    position: [0.398, -0.2725, 0.132]
    yaw: 2.169
    on: table
    mass: 0.08
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
goal:
  - (holding ?arm red)
