name: clutter_15_s10
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 15 objects, side grasps only; seed 10."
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
    position: [0.389, 0.018, 0.151]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0125
    height: 0.092
    position: [0.4335, 0.057, 0.146]
    yaw: 0.716
    on: table
    mass: 0.115
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj02
    shape: box
    size: [0.036, 0.033, 0.086]
    position: [0.3775, 0.078, 0.143]
    yaw: 1.763
    on: table
    mass: 0.1
    color: [0.2, 0.7, 0.75, 1]
  - name: obj03
    shape: box
    size: [0.033, 0.029, 0.109]
    position: [0.328, 0.039, 0.1545]
    yaw: 2.811
    on: table
    mass: 0.07
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj04
    shape: cylinder
    radius: 0.0135
    height: 0.089
    position: [0.3425, -0.0225, 0.1445]
    yaw: -2.425185307
    on: table
    mass: 0.09
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj05
    shape: cylinder
    radius: 0.0185
    height: 0.111
    position: [0.401, -0.0445, 0.1555]
    yaw: -1.378185307
    on: table
    mass: 0.09
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj06
    shape: box
    size: [0.033, 0.025, 0.098]
    position: [0.451, -0.003, 0.149]
    yaw: -0.3311853072
    on: table
    mass: 0.07
    color: [0.2, 0.45, 0.85, 1]
    features: [light]
  - name: obj07
    shape: cylinder
    radius: 0.013
    height: 0.068
    position: [0.4655, 0.4535, 0.134]
    yaw: -1.861
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj08
    shape: box
    size: [0.038, 0.037, 0.068]
    position: [0.4845, -0.443, 0.134]
    yaw: 1.255
    on: table
    mass: 0.135
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj09
    shape: cylinder
    radius: 0.0185
    height: 0.071
    position: [0.423, 0.438, 0.1355]
    yaw: -2.712
    on: table
    mass: 0.165
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj10
    shape: cylinder
    radius: 0.0155
    height: 0.061
    position: [0.422, -0.4565, 0.1305]
    yaw: 1.102
    on: table
    mass: 0.115
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj11
    shape: box
    size: [0.038, 0.033, 0.11]
    position: [0.4935, -0.1575, 0.155]
    yaw: 2.607
    on: table
    mass: 0.175
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj12
    shape: cylinder
    radius: 0.02
    height: 0.104
    position: [0.4805, 0.204, 0.152]
    yaw: -0.087
    on: table
    mass: 0.095
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj13
    shape: box
    size: [0.032, 0.028, 0.093]
    position: [0.4415, -0.2665, 0.1465]
    yaw: 2.308
    on: table
    mass: 0.105
    color: [0.6, 0.6, 0.6, 1]
  - name: obj14
    shape: cylinder
    radius: 0.014
    height: 0.064
    position: [0.404, -0.182, 0.132]
    yaw: -1.153
    on: table
    mass: 0.1
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj15
    shape: cylinder
    radius: 0.017
    height: 0.075
    position: [0.4275, -0.1005, 0.1375]
    yaw: 1.882
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
goal:
  - (holding ?arm red)
