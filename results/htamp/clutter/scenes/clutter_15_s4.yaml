name: clutter_15_s4
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 15 objects, side grasps only; seed 4."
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
    height: 0.102
    position: [0.397, 0.02, 0.151]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.017
    height: 0.096
    position: [0.4705, 0.029, 0.148]
    yaw: 0.122
    on: table
    mass: 0.1
    color: [0.55, 0.35, 0.75, 1]
  - name: obj02
    shape: box
    size: [0.032, 0.036, 0.099]
    position: [0.423, 0.0815, 0.1495]
    yaw: 1.17
    on: table
    mass: 0.105
    color: [0.9, 0.55, 0.2, 1]
  - name: obj03
    shape: box
    size: [0.027, 0.035, 0.115]
    position: [0.357, 0.073, 0.1575]
    yaw: 2.217
    on: table
    mass: 0.145
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj04
    shape: box
    size: [0.04, 0.027, 0.104]
    position: [0.3245, 0.011, 0.152]
    yaw: -3.019185307
    on: table
    mass: 0.17
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj05
    shape: cylinder
    radius: 0.0135
    height: 0.102
    position: [0.3695, -0.0455, 0.151]
    yaw: -1.972185307
    on: table
    mass: 0.195
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj06
    shape: box
    size: [0.025, 0.037, 0.104]
    position: [0.4355, -0.031, 0.152]
    yaw: -0.9251853072
    on: table
    mass: 0.07
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj07
    shape: cylinder
    radius: 0.0155
    height: 0.074
    position: [0.4765, 0.447, 0.137]
    yaw: 0.537
    on: table
    mass: 0.105
    color: [0.2, 0.7, 0.75, 1]
  - name: obj08
    shape: box
    size: [0.027, 0.041, 0.066]
    position: [0.454, -0.4205, 0.133]
    yaw: 1.767
    on: table
    mass: 0.14
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj09
    shape: cylinder
    radius: 0.0195
    height: 0.068
    position: [0.424, 0.4175, 0.134]
    yaw: 2.213
    on: table
    mass: 0.18
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj10
    shape: box
    size: [0.035, 0.033, 0.074]
    position: [0.5095, -0.4225, 0.137]
    yaw: 3.109
    on: table
    mass: 0.09
    color: [0.55, 0.35, 0.75, 1]
  - name: obj11
    shape: cylinder
    radius: 0.018
    height: 0.113
    position: [0.4385, 0.3275, 0.1565]
    yaw: 1.084
    on: table
    mass: 0.145
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj12
    shape: box
    size: [0.041, 0.026, 0.079]
    position: [0.3845, -0.223, 0.1395]
    yaw: 2.762
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj13
    shape: box
    size: [0.041, 0.032, 0.087]
    position: [0.456, 0.2375, 0.1435]
    yaw: -1.364
    on: table
    mass: 0.105
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj14
    shape: cylinder
    radius: 0.016
    height: 0.084
    position: [0.249, -0.2895, 0.142]
    yaw: -0.959
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj15
    shape: cylinder
    radius: 0.0155
    height: 0.082
    position: [0.478, -0.256, 0.141]
    yaw: -3.047
    on: table
    mass: 0.11
    color: [0.6, 0.6, 0.6, 1]
goal:
  - (holding ?arm red)
