name: clutter_25_s5_v3
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 5, variant 3."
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
    height: 0.104
    position: [0.39, -0.001, 0.152]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0155
    height: 0.11
    position: [0.442, 0.047, 0.155]
    yaw: 0.748
    on: table
    mass: 0.105
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj02
    shape: box
    size: [0.029, 0.031, 0.089]
    position: [0.385, 0.0655, 0.1445]
    yaw: 1.645
    on: table
    mass: 0.085
    color: [0.2, 0.7, 0.75, 1]
  - name: obj03
    shape: box
    size: [0.034, 0.033, 0.094]
    position: [0.3275, 0.0415, 0.147]
    yaw: 2.543
    on: table
    mass: 0.17
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj04
    shape: cylinder
    radius: 0.0175
    height: 0.092
    position: [0.318, -0.0235, 0.146]
    yaw: -2.842185307
    on: table
    mass: 0.15
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj05
    shape: cylinder
    radius: 0.017
    height: 0.097
    position: [0.3645, -0.066, 0.1485]
    yaw: -1.945185307
    on: table
    mass: 0.055
    color: [0.2, 0.45, 0.85, 1]
    features: [light]
  - name: obj06
    shape: box
    size: [0.031, 0.035, 0.106]
    position: [0.427, -0.065, 0.153]
    yaw: -1.047185307
    on: table
    mass: 0.16
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj07
    shape: box
    size: [0.031, 0.032, 0.1]
    position: [0.461, -0.0115, 0.15]
    yaw: -0.1501853072
    on: table
    mass: 0.105
    color: [0.95, 0.8, 0.15, 1]
  - name: obj08
    shape: cylinder
    radius: 0.0195
    height: 0.062
    position: [0.469, 0.4225, 0.131]
    yaw: 0.403
    on: table
    mass: 0.085
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj09
    shape: cylinder
    radius: 0.0145
    height: 0.072
    position: [0.42, -0.4155, 0.136]
    yaw: -1.057
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj10
    shape: box
    size: [0.032, 0.027, 0.069]
    position: [0.417, 0.4565, 0.1345]
    yaw: -1.483
    on: table
    mass: 0.195
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj11
    shape: box
    size: [0.038, 0.033, 0.06]
    position: [0.465, -0.417, 0.13]
    yaw: 1.769
    on: table
    mass: 0.195
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj12
    shape: cylinder
    radius: 0.0145
    height: 0.1
    position: [0.4755, 0.2165, 0.15]
    yaw: 0.991
    on: table
    mass: 0.16
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj13
    shape: cylinder
    radius: 0.021
    height: 0.095
    position: [0.3875, -0.211, 0.1475]
    yaw: -2.955
    on: table
    mass: 0.05
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj14
    shape: box
    size: [0.038, 0.028, 0.104]
    position: [0.273, 0.2515, 0.152]
    yaw: -1.543
    on: table
    mass: 0.055
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj15
    shape: box
    size: [0.036, 0.036, 0.103]
    position: [0.473, -0.238, 0.1515]
    yaw: 1.257
    on: table
    mass: 0.14
    color: [0.2, 0.45, 0.85, 1]
  - name: obj16
    shape: cylinder
    radius: 0.017
    height: 0.091
    position: [0.4485, 0.2655, 0.1455]
    yaw: -2.557
    on: table
    mass: 0.07
    color: [0.6, 0.6, 0.6, 1]
    features: [light]
  - name: obj17
    shape: box
    size: [0.03, 0.027, 0.112]
    position: [0.4795, 0.0935, 0.156]
    yaw: -0.482
    on: table
    mass: 0.19
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj18
    shape: box
    size: [0.028, 0.025, 0.084]
    position: [0.4165, 0.1125, 0.142]
    yaw: 0.244
    on: table
    mass: 0.085
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj19
    shape: box
    size: [0.032, 0.04, 0.11]
    position: [0.366, 0.1895, 0.155]
    yaw: -0.135
    on: table
    mass: 0.19
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj20
    shape: cylinder
    radius: 0.0165
    height: 0.104
    position: [0.313, 0.19, 0.152]
    yaw: -2.951
    on: table
    mass: 0.055
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj21
    shape: cylinder
    radius: 0.016
    height: 0.091
    position: [0.311, 0.288, 0.1455]
    yaw: -0.411
    on: table
    mass: 0.17
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj22
    shape: cylinder
    radius: 0.0205
    height: 0.089
    position: [0.4255, -0.3075, 0.1445]
    yaw: -0.009
    on: table
    mass: 0.15
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj23
    shape: box
    size: [0.032, 0.038, 0.117]
    position: [0.437, 0.171, 0.1585]
    yaw: -0.894
    on: table
    mass: 0.13
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj24
    shape: cylinder
    radius: 0.0205
    height: 0.095
    position: [0.3215, -0.323, 0.1475]
    yaw: -0.846
    on: table
    mass: 0.16
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj25
    shape: cylinder
    radius: 0.014
    height: 0.12
    position: [0.385, -0.2655, 0.16]
    yaw: 2.205
    on: table
    mass: 0.07
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
goal:
  - (holding ?arm red)
