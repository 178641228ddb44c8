name: clutter_20_s9_v2
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 9, variant 2."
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
    height: 0.103
    position: [0.381, 0.024, 0.1515]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0195
    height: 0.087
    position: [0.45, 0.0265, 0.1435]
    yaw: 0.039
    on: table
    mass: 0.11
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj02
    shape: cylinder
    radius: 0.0165
    height: 0.088
    position: [0.412, 0.0825, 0.144]
    yaw: 1.087
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj03
    shape: box
    size: [0.033, 0.04, 0.086]
    position: [0.3455, 0.08, 0.143]
    yaw: 2.134
    on: table
    mass: 0.125
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj04
    shape: cylinder
    radius: 0.0155
    height: 0.107
    position: [0.317, 0.0215, 0.1535]
    yaw: -3.102185307
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
  - name: obj05
    shape: box
    size: [0.03, 0.03, 0.105]
    position: [0.351, -0.033, 0.1525]
    yaw: -2.055185307
    on: table
    mass: 0.145
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj06
    shape: box
    size: [0.037, 0.031, 0.106]
    position: [0.4165, -0.0325, 0.153]
    yaw: -1.008185307
    on: table
    mass: 0.15
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj07
    shape: cylinder
    radius: 0.0195
    height: 0.078
    position: [0.5125, 0.416, 0.139]
    yaw: -0.906
    on: table
    mass: 0.115
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj08
    shape: cylinder
    radius: 0.017
    height: 0.062
    position: [0.471, -0.431, 0.131]
    yaw: -2.714
    on: table
    mass: 0.19
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj09
    shape: box
    size: [0.04, 0.038, 0.06]
    position: [0.443, 0.44, 0.13]
    yaw: -2.567
    on: table
    mass: 0.12
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj10
    shape: cylinder
    radius: 0.016
    height: 0.08
    position: [0.429, -0.414, 0.14]
    yaw: -0.394
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj11
    shape: box
    size: [0.034, 0.037, 0.062]
    position: [0.377, 0.2215, 0.131]
    yaw: 1.934
    on: table
    mass: 0.19
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj12
    shape: box
    size: [0.037, 0.041, 0.094]
    position: [0.311, 0.2865, 0.147]
    yaw: -1.217
    on: table
    mass: 0.105
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj13
    shape: cylinder
    radius: 0.017
    height: 0.089
    position: [0.452, 0.185, 0.1445]
    yaw: 2.437
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj14
    shape: box
    size: [0.04, 0.041, 0.069]
    position: [0.4705, -0.2975, 0.1345]
    yaw: 1.36
    on: table
    mass: 0.1
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj15
    shape: cylinder
    radius: 0.018
    height: 0.064
    position: [0.485, 0.2505, 0.132]
    yaw: 1.11
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj16
    shape: cylinder
    radius: 0.014
    height: 0.063
    position: [0.3505, -0.314, 0.1315]
    yaw: -0.248
    on: table
    mass: 0.135
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj17
    shape: cylinder
    radius: 0.017
    height: 0.093
    position: [0.475, 0.074, 0.1465]
    yaw: 2.225
    on: table
    mass: 0.17
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj18
    shape: cylinder
    radius: 0.0175
    height: 0.065
    position: [0.3045, -0.3005, 0.1325]
    yaw: -1.999
    on: table
    mass: 0.095
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj19
    shape: cylinder
    radius: 0.0185
    height: 0.119
    position: [0.3625, -0.171, 0.1595]
    yaw: -2.426
    on: table
    mass: 0.155
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj20
    shape: box
    size: [0.028, 0.032, 0.086]
    position: [0.459, 0.1275, 0.143]
    yaw: -3.048
    on: table
    mass: 0.085
    color: [0.9, 0.55, 0.2, 1]
goal:
  - (holding ?arm red)
