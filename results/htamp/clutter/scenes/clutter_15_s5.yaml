name: clutter_15_s5
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 15 objects, side grasps only; seed 5."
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
    height: 0.109
    position: [0.401, -0.015, 0.1545]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.039, 0.034, 0.096]
    position: [0.446, 0.036, 0.148]
    yaw: 0.85
    on: table
    mass: 0.05
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj02
    shape: cylinder
    radius: 0.0175
    height: 0.106
    position: [0.3795, 0.0485, 0.153]
    yaw: 1.897
    on: table
    mass: 0.11
    color: [0.55, 0.35, 0.75, 1]
  - name: obj03
    shape: box
    size: [0.026, 0.028, 0.087]
    position: [0.34, -0.003, 0.1435]
    yaw: 2.944
    on: table
    mass: 0.165
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj04
    shape: box
    size: [0.031, 0.036, 0.1]
    position: [0.358, -0.0635, 0.15]
    yaw: -2.292185307
    on: table
    mass: 0.18
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj05
    shape: cylinder
    radius: 0.016
    height: 0.089
    position: [0.4215, -0.0755, 0.1445]
    yaw: -1.244185307
    on: table
    mass: 0.125
    color: [0.15, 0.65, 0.3, 1]
  - name: obj06
    shape: cylinder
    radius: 0.016
    height: 0.11
    position: [0.466, -0.028, 0.155]
    yaw: -0.1971853072
    on: table
    mass: 0.08
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj07
    shape: cylinder
    radius: 0.0145
    height: 0.076
    position: [0.452, 0.455, 0.138]
    yaw: 0.625
    on: table
    mass: 0.145
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj08
    shape: box
    size: [0.032, 0.035, 0.066]
    position: [0.4945, -0.425, 0.133]
    yaw: -0.576
    on: table
    mass: 0.2
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj09
    shape: cylinder
    radius: 0.013
    height: 0.063
    position: [0.455, 0.412, 0.1315]
    yaw: 2.879
    on: table
    mass: 0.065
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj10
    shape: cylinder
    radius: 0.0165
    height: 0.073
    position: [0.441, -0.43, 0.1365]
    yaw: 2.161
    on: table
    mass: 0.15
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj11
    shape: box
    size: [0.031, 0.029, 0.076]
    position: [0.2375, 0.2695, 0.138]
    yaw: -1.402
    on: table
    mass: 0.085
    color: [0.2, 0.7, 0.75, 1]
  - name: obj12
    shape: box
    size: [0.028, 0.037, 0.091]
    position: [0.4185, -0.133, 0.1455]
    yaw: 2.51
    on: table
    mass: 0.085
    color: [0.9, 0.55, 0.2, 1]
  - name: obj13
    shape: cylinder
    radius: 0.019
    height: 0.07
    position: [0.501, -0.3065, 0.135]
    yaw: 2.971
    on: table
    mass: 0.1
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj14
    shape: cylinder
    radius: 0.0175
    height: 0.086
    position: [0.501, 0.051, 0.143]
    yaw: -1.056
    on: table
    mass: 0.145
    color: [0.15, 0.65, 0.3, 1]
  - name: obj15
    shape: box
    size: [0.026, 0.036, 0.073]
    position: [0.4445, 0.267, 0.1365]
    yaw: -1.622
    on: table
    mass: 0.095
    color: [0.95, 0.8, 0.15, 1]
goal:
  - (holding ?arm red)
