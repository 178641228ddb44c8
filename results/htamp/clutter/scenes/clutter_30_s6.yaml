name: clutter_30_s6
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 6."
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
    height: 0.098
    position: [0.387, 0.011, 0.149]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.014
    height: 0.108
    position: [0.444, 0.0595, 0.154]
    yaw: 0.705
    on: table
    mass: 0.165
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj02
    shape: box
    size: [0.028, 0.027, 0.095]
    position: [0.3845, 0.083, 0.1475]
    yaw: 1.602
    on: table
    mass: 0.125
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj03
    shape: box
    size: [0.035, 0.035, 0.105]
    position: [0.33, 0.0535, 0.1525]
    yaw: 2.5
    on: table
    mass: 0.065
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj04
    shape: cylinder
    radius: 0.0135
    height: 0.116
    position: [0.3155, -0.0075, 0.158]
    yaw: -2.886185307
    on: table
    mass: 0.155
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj05
    shape: cylinder
    radius: 0.0155
    height: 0.098
    position: [0.3575, -0.055, 0.149]
    yaw: -1.988185307
    on: table
    mass: 0.085
    color: [0.45, 0.3, 0.2, 1]
  - name: obj06
    shape: box
    size: [0.026, 0.033, 0.107]
    position: [0.418, -0.0485, 0.1535]
    yaw: -1.090185307
    on: table
    mass: 0.155
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj07
    shape: cylinder
    radius: 0.015
    height: 0.111
    position: [0.459, -0.003, 0.1555]
    yaw: -0.1931853072
    on: table
    mass: 0.11
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj08
    shape: cylinder
    radius: 0.013
    height: 0.067
    position: [0.471, 0.439, 0.1335]
    yaw: -1.508
    on: table
    mass: 0.075
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj09
    shape: box
    size: [0.031, 0.027, 0.078]
    position: [0.488, -0.4195, 0.139]
    yaw: 0.914
    on: table
    mass: 0.195
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj10
    shape: cylinder
    radius: 0.0155
    height: 0.069
    position: [0.4185, 0.429, 0.1345]
    yaw: -1.696
    on: table
    mass: 0.17
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj11
    shape: cylinder
    radius: 0.019
    height: 0.063
    position: [0.4465, -0.4435, 0.1315]
    yaw: -0.369
    on: table
    mass: 0.17
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj12
    shape: cylinder
    radius: 0.019
    height: 0.07
    position: [0.5115, 0.4265, 0.135]
    yaw: -0.236
    on: table
    mass: 0.105
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj13
    shape: cylinder
    radius: 0.0185
    height: 0.069
    position: [0.519, -0.4515, 0.1345]
    yaw: 2.402
    on: table
    mass: 0.11
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj14
    shape: box
    size: [0.029, 0.027, 0.101]
    position: [0.4095, 0.151, 0.1505]
    yaw: -1.279
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj15
    shape: cylinder
    radius: 0.0165
    height: 0.111
    position: [0.274, 0.293, 0.1555]
    yaw: -1.155
    on: table
    mass: 0.13
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj16
    shape: box
    size: [0.039, 0.033, 0.109]
    position: [0.395, -0.206, 0.1545]
    yaw: 0.638
    on: table
    mass: 0.105
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj17
    shape: box
    size: [0.027, 0.026, 0.076]
    position: [0.366, -0.2435, 0.138]
    yaw: 0.762
    on: table
    mass: 0.14
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj18
    shape: box
    size: [0.031, 0.034, 0.113]
    position: [0.4035, 0.2455, 0.1565]
    yaw: 2.735
    on: table
    mass: 0.17
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj19
    shape: box
    size: [0.029, 0.034, 0.101]
    position: [0.49, 0.164, 0.1505]
    yaw: 0.365
    on: table
    mass: 0.19
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj20
    shape: cylinder
    radius: 0.017
    height: 0.09
    position: [0.4945, 0.242, 0.145]
    yaw: -1.661
    on: table
    mass: 0.085
    color: [0.95, 0.8, 0.15, 1]
  - name: obj21
    shape: box
    size: [0.037, 0.026, 0.062]
    position: [0.3855, 0.3035, 0.131]
    yaw: -0.406
    on: table
    mass: 0.085
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj22
    shape: cylinder
    radius: 0.0125
    height: 0.091
    position: [0.2645, 0.2305, 0.1455]
    yaw: -1.054
    on: table
    mass: 0.06
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj23
    shape: box
    size: [0.041, 0.033, 0.08]
    position: [0.399, -0.288, 0.14]
    yaw: 0.561
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj24
    shape: box
    size: [0.035, 0.041, 0.074]
    position: [0.356, 0.213, 0.137]
    yaw: -2.716
    on: table
    mass: 0.06
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj25
    shape: cylinder
    radius: 0.014
    height: 0.106
    position: [0.4795, -0.298, 0.153]
    yaw: -2.794
    on: table
    mass: 0.16
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj26
    shape: box
    size: [0.038, 0.031, 0.075]
    position: [0.496, 0.324, 0.1375]
    yaw: 1.523
    on: table
    mass: 0.07
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj27
    shape: box
    size: [0.035, 0.036, 0.075]
    position: [0.4225, 0.333, 0.1375]
    yaw: 2.41
    on: table
    mass: 0.115
    color: [0.15, 0.65, 0.3, 1]
  - name: obj28
    shape: cylinder
    radius: 0.019
    height: 0.098
    position: [0.47, -0.2015, 0.149]
    yaw: 1.746
    on: table
    mass: 0.095
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj29
    shape: box
    size: [0.037, 0.04, 0.069]
    position: [0.327, -0.308, 0.1345]
    yaw: -0.19
    on: table
    mass: 0.15
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj30
    shape: box
    size: [0.025, 0.031, 0.068]
    position: [0.471, -0.1355, 0.134]
    yaw: -1.984
    on: table
    mass: 0.095
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
goal:
  - (holding ?arm red)
