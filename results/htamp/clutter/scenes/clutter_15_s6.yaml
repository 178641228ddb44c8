name: clutter_15_s6
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 15 objects, side grasps only; seed 6."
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
    height: 0.1
    position: [0.407, -0.012, 0.15]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.017
    height: 0.088
    position: [0.4695, 0.021, 0.144]
    yaw: 0.487
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
  - name: obj02
    shape: box
    size: [0.03, 0.036, 0.104]
    position: [0.4095, 0.056, 0.152]
    yaw: 1.534
    on: table
    mass: 0.13
    color: [0.6, 0.6, 0.6, 1]
  - name: obj03
    shape: box
    size: [0.039, 0.036, 0.096]
    position: [0.345, 0.027, 0.148]
    yaw: 2.581
    on: table
    mass: 0.075
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj04
    shape: cylinder
    radius: 0.013
    height: 0.088
    position: [0.3515, -0.0415, 0.144]
    yaw: -2.655185307
    on: table
    mass: 0.185
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj05
    shape: box
    size: [0.027, 0.036, 0.118]
    position: [0.4045, -0.0745, 0.159]
    yaw: -1.608185307
    on: table
    mass: 0.12
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj06
    shape: cylinder
    radius: 0.013
    height: 0.088
    position: [0.4605, -0.0455, 0.144]
    yaw: -0.5601853072
    on: table
    mass: 0.055
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj07
    shape: cylinder
    radius: 0.0165
    height: 0.073
    position: [0.477, 0.431, 0.1365]
    yaw: -0.856
    on: table
    mass: 0.065
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj08
    shape: box
    size: [0.029, 0.034, 0.066]
    position: [0.4575, -0.4495, 0.133]
    yaw: 0.448
    on: table
    mass: 0.12
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj09
    shape: cylinder
    radius: 0.016
    height: 0.077
    position: [0.5235, 0.4155, 0.1385]
    yaw: 1.348
    on: table
    mass: 0.165
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj10
    shape: box
    size: [0.027, 0.026, 0.079]
    position: [0.424, -0.4135, 0.1395]
    yaw: 0.36
    on: table
    mass: 0.105
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj11
    shape: cylinder
    radius: 0.0185
    height: 0.094
    position: [0.4525, 0.181, 0.147]
    yaw: -1.065
    on: table
    mass: 0.19
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj12
    shape: cylinder
    radius: 0.013
    height: 0.073
    position: [0.2505, 0.325, 0.1365]
    yaw: 1.177
    on: table
    mass: 0.07
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj13
    shape: box
    size: [0.029, 0.029, 0.114]
    position: [0.327, -0.302, 0.157]
    yaw: -3.01
    on: table
    mass: 0.145
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj14
    shape: cylinder
    radius: 0.014
    height: 0.117
    position: [0.4015, -0.1475, 0.1585]
    yaw: 1.293
    on: table
    mass: 0.115
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj15
    shape: cylinder
    radius: 0.021
    height: 0.061
    position: [0.3665, 0.192, 0.1305]
    yaw: -2.078
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
goal:
  - (holding ?arm red)
