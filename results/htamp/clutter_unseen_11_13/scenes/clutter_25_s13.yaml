name: clutter_25_s13_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 13, variant 1."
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
    height: 0.11
    position: [0.416, 0.014, 0.155]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.014
    height: 0.091
    position: [0.477, 0.034, 0.1455]
    yaw: 0.314
    on: table
    mass: 0.12
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj02
    shape: cylinder
    radius: 0.0135
    height: 0.103
    position: [0.44, 0.078, 0.1515]
    yaw: 1.212
    on: table
    mass: 0.095
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj03
    shape: box
    size: [0.032, 0.031, 0.097]
    position: [0.3825, 0.07, 0.1485]
    yaw: 2.11
    on: table
    mass: 0.155
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj04
    shape: cylinder
    radius: 0.016
    height: 0.087
    position: [0.3465, 0.0235, 0.1435]
    yaw: 3.007
    on: table
    mass: 0.155
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj05
    shape: cylinder
    radius: 0.014
    height: 0.111
    position: [0.3675, -0.0325, 0.1555]
    yaw: -2.378185307
    on: table
    mass: 0.19
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj06
    shape: box
    size: [0.032, 0.029, 0.111]
    position: [0.4225, -0.0555, 0.1555]
    yaw: -1.481185307
    on: table
    mass: 0.065
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj07
    shape: box
    size: [0.031, 0.027, 0.112]
    position: [0.4745, -0.0245, 0.156]
    yaw: -0.5831853072
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj08
    shape: box
    size: [0.031, 0.042, 0.072]
    position: [0.443, 0.4235, 0.136]
    yaw: 2.885
    on: table
    mass: 0.1
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj09
    shape: box
    size: [0.03, 0.039, 0.074]
    position: [0.509, -0.4185, 0.137]
    yaw: -0.122
    on: table
    mass: 0.05
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj10
    shape: box
    size: [0.038, 0.031, 0.078]
    position: [0.515, 0.42, 0.139]
    yaw: -2.85
    on: table
    mass: 0.165
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj11
    shape: box
    size: [0.035, 0.029, 0.069]
    position: [0.4255, -0.4225, 0.1345]
    yaw: -2.62
    on: table
    mass: 0.095
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj12
    shape: cylinder
    radius: 0.0175
    height: 0.113
    position: [0.501, 0.26, 0.1565]
    yaw: 1.568
    on: table
    mass: 0.06
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj13
    shape: cylinder
    radius: 0.0165
    height: 0.066
    position: [0.406, -0.117, 0.133]
    yaw: -2.113
    on: table
    mass: 0.07
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj14
    shape: box
    size: [0.042, 0.033, 0.083]
    position: [0.4785, -0.1045, 0.1415]
    yaw: 1.082
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj15
    shape: cylinder
    radius: 0.0135
    height: 0.092
    position: [0.455, -0.2075, 0.146]
    yaw: -1.293
    on: table
    mass: 0.17
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj16
    shape: cylinder
    radius: 0.017
    height: 0.078
    position: [0.3575, 0.3095, 0.139]
    yaw: 2.826
    on: table
    mass: 0.07
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj17
    shape: box
    size: [0.034, 0.026, 0.11]
    position: [0.2985, -0.293, 0.155]
    yaw: 1.402
    on: table
    mass: 0.08
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj18
    shape: box
    size: [0.038, 0.026, 0.106]
    position: [0.381, -0.1925, 0.153]
    yaw: 0.709
    on: table
    mass: 0.07
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj19
    shape: box
    size: [0.04, 0.03, 0.11]
    position: [0.39, 0.238, 0.155]
    yaw: -0.737
    on: table
    mass: 0.135
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj20
    shape: cylinder
    radius: 0.0145
    height: 0.112
    position: [0.4835, 0.1745, 0.156]
    yaw: -1.668
    on: table
    mass: 0.125
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj21
    shape: box
    size: [0.032, 0.037, 0.103]
    position: [0.4875, -0.2705, 0.1515]
    yaw: -0.941
    on: table
    mass: 0.18
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj22
    shape: box
    size: [0.031, 0.035, 0.061]
    position: [0.3775, -0.2485, 0.1305]
    yaw: 2.696
    on: table
    mass: 0.17
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj23
    shape: box
    size: [0.026, 0.032, 0.065]
    position: [0.437, 0.31, 0.1325]
    yaw: -2.849
    on: table
    mass: 0.05
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj24
    shape: cylinder
    radius: 0.0185
    height: 0.104
    position: [0.2935, -0.22, 0.152]
    yaw: -0.088
    on: table
    mass: 0.18
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj25
    shape: box
    size: [0.039, 0.032, 0.067]
    position: [0.4335, -0.2765, 0.1335]
    yaw: 0.262
    on: table
    mass: 0.13
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
goal:
  - (holding ?arm red)
