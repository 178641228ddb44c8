name: clutter_20_s10_v6
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 10, variant 6."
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
    height: 0.107
    position: [0.42, -0.017, 0.1535]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.034, 0.033, 0.116]
    position: [0.463, 0.0325, 0.158]
    yaw: 0.855
    on: table
    mass: 0.185
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj02
    shape: cylinder
    radius: 0.0155
    height: 0.088
    position: [0.399, 0.044, 0.144]
    yaw: 1.902
    on: table
    mass: 0.185
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj03
    shape: box
    size: [0.027, 0.031, 0.086]
    position: [0.3595, -0.005, 0.143]
    yaw: 2.95
    on: table
    mass: 0.195
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj04
    shape: cylinder
    radius: 0.0195
    height: 0.119
    position: [0.377, -0.0665, 0.1595]
    yaw: -2.286185307
    on: table
    mass: 0.08
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj05
    shape: cylinder
    radius: 0.0165
    height: 0.112
    position: [0.4415, -0.0795, 0.156]
    yaw: -1.239185307
    on: table
    mass: 0.16
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj06
    shape: box
    size: [0.038, 0.03, 0.118]
    position: [0.4875, -0.03, 0.159]
    yaw: -0.1921853072
    on: table
    mass: 0.06
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj07
    shape: box
    size: [0.034, 0.031, 0.07]
    position: [0.428, 0.43, 0.135]
    yaw: 0.832
    on: table
    mass: 0.125
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj08
    shape: box
    size: [0.04, 0.031, 0.063]
    position: [0.4345, -0.4515, 0.1315]
    yaw: 2.908
    on: table
    mass: 0.07
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj09
    shape: box
    size: [0.027, 0.038, 0.065]
    position: [0.4975, 0.436, 0.1325]
    yaw: -0.726
    on: table
    mass: 0.195
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.0195
    height: 0.071
    position: [0.509, -0.428, 0.1355]
    yaw: 2.768
    on: table
    mass: 0.195
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj11
    shape: cylinder
    radius: 0.018
    height: 0.083
    position: [0.4115, -0.338, 0.1415]
    yaw: 2.401
    on: table
    mass: 0.18
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj12
    shape: cylinder
    radius: 0.019
    height: 0.07
    position: [0.319, -0.3105, 0.135]
    yaw: 2.727
    on: table
    mass: 0.135
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj13
    shape: box
    size: [0.026, 0.037, 0.106]
    position: [0.287, 0.1045, 0.153]
    yaw: -2.896
    on: table
    mass: 0.07
    color: [0.6, 0.6, 0.6, 1]
    features: [light]
  - name: obj14
    shape: box
    size: [0.03, 0.034, 0.106]
    position: [0.4585, -0.267, 0.153]
    yaw: 2.874
    on: table
    mass: 0.15
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj15
    shape: cylinder
    radius: 0.014
    height: 0.114
    position: [0.4855, -0.1935, 0.157]
    yaw: 2.877
    on: table
    mass: 0.17
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj16
    shape: cylinder
    radius: 0.0205
    height: 0.105
    position: [0.424, 0.3195, 0.1525]
    yaw: -0.716
    on: table
    mass: 0.13
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj17
    shape: cylinder
    radius: 0.015
    height: 0.077
    position: [0.287, 0.297, 0.1385]
    yaw: 0.579
    on: table
    mass: 0.165
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj18
    shape: cylinder
    radius: 0.0155
    height: 0.106
    position: [0.2425, 0.2555, 0.153]
    yaw: 1.412
    on: table
    mass: 0.115
    color: [0.2, 0.7, 0.75, 1]
  - name: obj19
    shape: box
    size: [0.042, 0.034, 0.103]
    position: [0.3385, 0.3255, 0.1515]
    yaw: -0.831
    on: table
    mass: 0.115
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj20
    shape: box
    size: [0.029, 0.031, 0.104]
    position: [0.4865, 0.2045, 0.152]
    yaw: 3.117
    on: table
    mass: 0.08
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
goal:
  - (holding ?arm red)
