name: clutter_20_s10_v3
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 10, variant 3."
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
    height: 0.099
    position: [0.407, 0.003, 0.1495]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.014
    height: 0.117
    position: [0.4635, 0.011, 0.1585]
    yaw: 0.138
    on: table
    mass: 0.11
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj02
    shape: cylinder
    radius: 0.015
    height: 0.086
    position: [0.429, 0.0575, 0.143]
    yaw: 1.185
    on: table
    mass: 0.105
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj03
    shape: cylinder
    radius: 0.013
    height: 0.107
    position: [0.3695, 0.051, 0.1535]
    yaw: 2.232
    on: table
    mass: 0.08
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj04
    shape: box
    size: [0.035, 0.031, 0.117]
    position: [0.3445, -0.0055, 0.1585]
    yaw: -3.004185307
    on: table
    mass: 0.195
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj05
    shape: box
    size: [0.035, 0.025, 0.1]
    position: [0.3825, -0.0575, 0.15]
    yaw: -1.956185307
    on: table
    mass: 0.125
    color: [0.55, 0.35, 0.75, 1]
  - name: obj06
    shape: cylinder
    radius: 0.018
    height: 0.101
    position: [0.444, -0.0445, 0.1505]
    yaw: -0.9091853072
    on: table
    mass: 0.1
    color: [0.15, 0.65, 0.3, 1]
  - name: obj07
    shape: cylinder
    radius: 0.019
    height: 0.061
    position: [0.5125, 0.4295, 0.1305]
    yaw: 1.032
    on: table
    mass: 0.13
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj08
    shape: cylinder
    radius: 0.015
    height: 0.061
    position: [0.4615, -0.446, 0.1305]
    yaw: 1.646
    on: table
    mass: 0.055
    color: [0.9, 0.55, 0.2, 1]
    features: [small, light]
  - name: obj09
    shape: cylinder
    radius: 0.013
    height: 0.064
    position: [0.4705, 0.4255, 0.132]
    yaw: 2.605
    on: table
    mass: 0.14
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj10
    shape: cylinder
    radius: 0.0145
    height: 0.07
    position: [0.5, -0.4195, 0.135]
    yaw: 1.496
    on: table
    mass: 0.125
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj11
    shape: box
    size: [0.032, 0.035, 0.076]
    position: [0.473, -0.2305, 0.138]
    yaw: -2.016
    on: table
    mass: 0.17
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj12
    shape: cylinder
    radius: 0.014
    height: 0.094
    position: [0.2785, -0.093, 0.147]
    yaw: 1.462
    on: table
    mass: 0.19
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj13
    shape: box
    size: [0.039, 0.037, 0.103]
    position: [0.4015, 0.211, 0.1515]
    yaw: 2.505
    on: table
    mass: 0.14
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj14
    shape: cylinder
    radius: 0.0135
    height: 0.102
    position: [0.244, -0.1695, 0.151]
    yaw: 0.481
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj15
    shape: box
    size: [0.037, 0.026, 0.092]
    position: [0.4275, -0.326, 0.146]
    yaw: 2.926
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
  - name: obj16
    shape: cylinder
    radius: 0.0155
    height: 0.092
    position: [0.4575, 0.3005, 0.146]
    yaw: -1.988
    on: table
    mass: 0.1
    color: [0.2, 0.7, 0.75, 1]
  - name: obj17
    shape: cylinder
    radius: 0.013
    height: 0.077
    position: [0.365, 0.239, 0.1385]
    yaw: 0.72
    on: table
    mass: 0.18
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj18
    shape: cylinder
    radius: 0.0205
    height: 0.109
    position: [0.477, -0.2845, 0.1545]
    yaw: -0.119
    on: table
    mass: 0.19
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj19
    shape: box
    size: [0.031, 0.028, 0.083]
    position: [0.2625, -0.3265, 0.1415]
    yaw: -0.742
    on: table
    mass: 0.11
    color: [0.2, 0.7, 0.75, 1]
  - name: obj20
    shape: box
    size: [0.042, 0.038, 0.114]
    position: [0.436, -0.178, 0.157]
    yaw: 0.143
    on: table
    mass: 0.14
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
goal:
  - (holding ?arm red)
