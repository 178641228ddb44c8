name: clutter_20_s2_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 2, variant 1."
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
    height: 0.109
    position: [0.391, -0.03, 0.1545]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.034, 0.035, 0.113]
    position: [0.46, -0.0105, 0.1565]
    yaw: 0.275
    on: table
    mass: 0.075
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj02
    shape: box
    size: [0.036, 0.039, 0.11]
    position: [0.4085, 0.0395, 0.155]
    yaw: 1.322
    on: table
    mass: 0.16
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj03
    shape: cylinder
    radius: 0.015
    height: 0.117
    position: [0.342, 0.018, 0.1585]
    yaw: 2.369
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj04
    shape: cylinder
    radius: 0.017
    height: 0.097
    position: [0.32, -0.05, 0.1485]
    yaw: -2.866185307
    on: table
    mass: 0.14
    color: [0.2, 0.7, 0.75, 1]
  - name: obj05
    shape: box
    size: [0.035, 0.025, 0.086]
    position: [0.3725, -0.103, 0.143]
    yaw: -1.819185307
    on: table
    mass: 0.2
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj06
    shape: cylinder
    radius: 0.0165
    height: 0.109
    position: [0.4425, -0.08, 0.1545]
    yaw: -0.7721853072
    on: table
    mass: 0.055
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj07
    shape: box
    size: [0.039, 0.039, 0.065]
    position: [0.4305, 0.422, 0.1325]
    yaw: 1.929
    on: table
    mass: 0.14
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj08
    shape: cylinder
    radius: 0.0135
    height: 0.077
    position: [0.5025, -0.4115, 0.1385]
    yaw: 2.938
    on: table
    mass: 0.135
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj09
    shape: box
    size: [0.036, 0.037, 0.067]
    position: [0.4845, 0.4475, 0.1335]
    yaw: 0.113
    on: table
    mass: 0.18
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj10
    shape: box
    size: [0.036, 0.025, 0.071]
    position: [0.427, -0.426, 0.1355]
    yaw: 1.437
    on: table
    mass: 0.145
    color: [0.9, 0.55, 0.2, 1]
  - name: obj11
    shape: box
    size: [0.025, 0.042, 0.079]
    position: [0.4715, 0.0735, 0.1395]
    yaw: 2.916
    on: table
    mass: 0.16
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj12
    shape: cylinder
    radius: 0.015
    height: 0.112
    position: [0.459, 0.2725, 0.156]
    yaw: 1.804
    on: table
    mass: 0.09
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj13
    shape: cylinder
    radius: 0.0175
    height: 0.069
    position: [0.2565, 0.3155, 0.1345]
    yaw: -2.992
    on: table
    mass: 0.125
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj14
    shape: box
    size: [0.041, 0.032, 0.068]
    position: [0.488, 0.317, 0.134]
    yaw: -1.656
    on: table
    mass: 0.15
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj15
    shape: cylinder
    radius: 0.016
    height: 0.084
    position: [0.456, -0.154, 0.142]
    yaw: -2.833
    on: table
    mass: 0.16
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj16
    shape: box
    size: [0.041, 0.026, 0.065]
    position: [0.473, -0.3175, 0.1325]
    yaw: 1.08
    on: table
    mass: 0.105
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj17
    shape: cylinder
    radius: 0.016
    height: 0.092
    position: [0.475, 0.201, 0.146]
    yaw: -1.433
    on: table
    mass: 0.11
    color: [0.2, 0.7, 0.75, 1]
  - name: obj18
    shape: cylinder
    radius: 0.021
    height: 0.09
    position: [0.343, 0.2735, 0.145]
    yaw: -1.375
    on: table
    mass: 0.165
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj19
    shape: box
    size: [0.028, 0.041, 0.095]
    position: [0.3995, 0.133, 0.1475]
    yaw: 0.055
    on: table
    mass: 0.06
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj20
    shape: cylinder
    radius: 0.015
    height: 0.116
    position: [0.2575, -0.255, 0.158]
    yaw: -1.183
    on: table
    mass: 0.115
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
goal:
  - (holding ?arm red)
