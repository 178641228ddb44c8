name: clutter_15_s2
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 15 objects, side grasps only; seed 2."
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
    height: 0.096
    position: [0.384, 0.017, 0.148]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.029, 0.035, 0.107]
    position: [0.4525, 0.025, 0.1535]
    yaw: 0.119
    on: table
    mass: 0.13
    color: [0.95, 0.8, 0.15, 1]
  - name: obj02
    shape: box
    size: [0.035, 0.037, 0.106]
    position: [0.4115, 0.081, 0.153]
    yaw: 1.166
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
  - name: obj03
    shape: box
    size: [0.035, 0.037, 0.096]
    position: [0.342, 0.0735, 0.148]
    yaw: 2.214
    on: table
    mass: 0.175
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj04
    shape: cylinder
    radius: 0.019
    height: 0.113
    position: [0.312, 0.0085, 0.1565]
    yaw: -3.022185307
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj05
    shape: box
    size: [0.026, 0.032, 0.118]
    position: [0.3575, -0.0445, 0.159]
    yaw: -1.975185307
    on: table
    mass: 0.065
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj06
    shape: box
    size: [0.025, 0.026, 0.088]
    position: [0.425, -0.0375, 0.144]
    yaw: -0.9281853072
    on: table
    mass: 0.15
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj07
    shape: cylinder
    radius: 0.0155
    height: 0.06
    position: [0.4365, 0.42, 0.13]
    yaw: -1.759
    on: table
    mass: 0.175
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj08
    shape: box
    size: [0.031, 0.032, 0.075]
    position: [0.475, -0.4475, 0.1375]
    yaw: -3.129
    on: table
    mass: 0.105
    color: [0.9, 0.55, 0.2, 1]
  - name: obj09
    shape: box
    size: [0.03, 0.03, 0.064]
    position: [0.5015, 0.45, 0.132]
    yaw: -1.239
    on: table
    mass: 0.175
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj10
    shape: box
    size: [0.032, 0.031, 0.073]
    position: [0.432, -0.419, 0.1365]
    yaw: 1.269
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj11
    shape: box
    size: [0.034, 0.031, 0.101]
    position: [0.374, -0.307, 0.1505]
    yaw: -1.844
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj12
    shape: cylinder
    radius: 0.0145
    height: 0.082
    position: [0.424, 0.2215, 0.141]
    yaw: -0.82
    on: table
    mass: 0.195
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj13
    shape: cylinder
    radius: 0.018
    height: 0.1
    position: [0.3845, -0.2545, 0.15]
    yaw: -2.064
    on: table
    mass: 0.11
    color: [0.95, 0.8, 0.15, 1]
  - name: obj14
    shape: cylinder
    radius: 0.0165
    height: 0.093
    position: [0.431, 0.339, 0.1465]
    yaw: -1.411
    on: table
    mass: 0.17
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj15
    shape: cylinder
    radius: 0.015
    height: 0.101
    position: [0.3415, 0.195, 0.1505]
    yaw: -2.692
    on: table
    mass: 0.065
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
goal:
  - (holding ?arm red)
