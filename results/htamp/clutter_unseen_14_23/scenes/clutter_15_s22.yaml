name: clutter_15_s22_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 15 objects, side grasps only; seed 22, variant 1."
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
    radius: 0.0205
    height: 0.105
    position: [0.416, 0.013, 0.1525]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.037, 0.034, 0.118]
    position: [0.4605, 0.069, 0.159]
    yaw: 0.895
    on: table
    mass: 0.12
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj02
    shape: box
    size: [0.037, 0.036, 0.117]
    position: [0.39, 0.079, 0.1585]
    yaw: 1.942
    on: table
    mass: 0.08
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj03
    shape: box
    size: [0.033, 0.034, 0.103]
    position: [0.344, 0.024, 0.1515]
    yaw: 2.989
    on: table
    mass: 0.125
    color: [0.45, 0.3, 0.2, 1]
  - name: obj04
    shape: cylinder
    radius: 0.0165
    height: 0.116
    position: [0.3735, -0.04, 0.158]
    yaw: -2.246185307
    on: table
    mass: 0.055
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj05
    shape: cylinder
    radius: 0.017
    height: 0.114
    position: [0.4415, -0.0525, 0.157]
    yaw: -1.199185307
    on: table
    mass: 0.1
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj06
    shape: box
    size: [0.04, 0.033, 0.111]
    position: [0.489, 0.002, 0.1555]
    yaw: -0.1521853072
    on: table
    mass: 0.08
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj07
    shape: cylinder
    radius: 0.0145
    height: 0.074
    position: [0.457, 0.4315, 0.137]
    yaw: -0.033
    on: table
    mass: 0.09
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj08
    shape: box
    size: [0.036, 0.039, 0.066]
    position: [0.4345, -0.425, 0.133]
    yaw: 0.573
    on: table
    mass: 0.165
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj09
    shape: cylinder
    radius: 0.019
    height: 0.075
    position: [0.511, 0.4425, 0.1375]
    yaw: -2.861
    on: table
    mass: 0.125
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj10
    shape: box
    size: [0.027, 0.034, 0.069]
    position: [0.499, -0.4365, 0.1345]
    yaw: -0.643
    on: table
    mass: 0.065
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj11
    shape: cylinder
    radius: 0.013
    height: 0.112
    position: [0.397, -0.272, 0.156]
    yaw: -2.659
    on: table
    mass: 0.17
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj12
    shape: box
    size: [0.028, 0.025, 0.073]
    position: [0.391, -0.328, 0.1365]
    yaw: 2.658
    on: table
    mass: 0.095
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj13
    shape: box
    size: [0.034, 0.027, 0.116]
    position: [0.4575, -0.1385, 0.158]
    yaw: -0.995
    on: table
    mass: 0.075
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj14
    shape: box
    size: [0.036, 0.028, 0.077]
    position: [0.4805, -0.2845, 0.1385]
    yaw: 1.486
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
  - name: obj15
    shape: box
    size: [0.04, 0.037, 0.066]
    position: [0.322, -0.3075, 0.133]
    yaw: 0.524
    on: table
    mass: 0.07
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
goal:
  - (holding ?arm red)
