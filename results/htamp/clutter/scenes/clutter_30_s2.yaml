name: clutter_30_s2_v6
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 2, variant 6."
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
    height: 0.096
    position: [0.4, 0.019, 0.148]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.033, 0.032, 0.115]
    position: [0.4595, 0.061, 0.1575]
    yaw: 0.613
    on: table
    mass: 0.135
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj02
    shape: cylinder
    radius: 0.0175
    height: 0.107
    position: [0.405, 0.098, 0.1535]
    yaw: 1.511
    on: table
    mass: 0.185
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj03
    shape: box
    size: [0.033, 0.027, 0.093]
    position: [0.342, 0.071, 0.1465]
    yaw: 2.408
    on: table
    mass: 0.07
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj04
    shape: cylinder
    radius: 0.0135
    height: 0.106
    position: [0.3275, 0.007, 0.153]
    yaw: -2.977185307
    on: table
    mass: 0.11
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj05
    shape: box
    size: [0.031, 0.033, 0.113]
    position: [0.365, -0.044, 0.1565]
    yaw: -2.080185307
    on: table
    mass: 0.2
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj06
    shape: cylinder
    radius: 0.014
    height: 0.095
    position: [0.427, -0.0465, 0.1475]
    yaw: -1.182185307
    on: table
    mass: 0.07
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj07
    shape: box
    size: [0.027, 0.036, 0.108]
    position: [0.47, -0.0015, 0.154]
    yaw: -0.2841853072
    on: table
    mass: 0.06
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj08
    shape: box
    size: [0.026, 0.037, 0.063]
    position: [0.472, 0.4415, 0.1315]
    yaw: -2.604
    on: table
    mass: 0.195
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj09
    shape: box
    size: [0.027, 0.025, 0.062]
    position: [0.4955, -0.4255, 0.131]
    yaw: 1.019
    on: table
    mass: 0.195
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.0175
    height: 0.071
    position: [0.4235, 0.453, 0.1355]
    yaw: 0.291
    on: table
    mass: 0.08
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj11
    shape: cylinder
    radius: 0.0145
    height: 0.065
    position: [0.4225, -0.4195, 0.1325]
    yaw: 2.75
    on: table
    mass: 0.18
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj12
    shape: box
    size: [0.027, 0.042, 0.069]
    position: [0.5215, 0.4375, 0.1345]
    yaw: 0.033
    on: table
    mass: 0.155
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj13
    shape: cylinder
    radius: 0.019
    height: 0.063
    position: [0.4575, -0.4515, 0.1315]
    yaw: 0.098
    on: table
    mass: 0.11
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj14
    shape: box
    size: [0.038, 0.033, 0.098]
    position: [0.3025, 0.2545, 0.149]
    yaw: 1.269
    on: table
    mass: 0.1
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj15
    shape: cylinder
    radius: 0.017
    height: 0.063
    position: [0.3035, 0.339, 0.1315]
    yaw: -2.644
    on: table
    mass: 0.17
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj16
    shape: box
    size: [0.039, 0.039, 0.065]
    position: [0.3705, -0.2455, 0.1325]
    yaw: 1.183
    on: table
    mass: 0.19
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj17
    shape: cylinder
    radius: 0.0195
    height: 0.099
    position: [0.3095, -0.323, 0.1495]
    yaw: -3.137
    on: table
    mass: 0.185
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj18
    shape: cylinder
    radius: 0.021
    height: 0.081
    position: [0.2415, -0.328, 0.1405]
    yaw: -1.176
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj19
    shape: cylinder
    radius: 0.013
    height: 0.106
    position: [0.2625, 0.2615, 0.153]
    yaw: 1.577
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj20
    shape: box
    size: [0.041, 0.028, 0.092]
    position: [0.4625, -0.1645, 0.146]
    yaw: 1.263
    on: table
    mass: 0.065
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj21
    shape: cylinder
    radius: 0.018
    height: 0.072
    position: [0.3555, 0.1705, 0.136]
    yaw: 2.297
    on: table
    mass: 0.075
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj22
    shape: cylinder
    radius: 0.015
    height: 0.063
    position: [0.424, 0.1905, 0.1315]
    yaw: 0.813
    on: table
    mass: 0.1
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj23
    shape: cylinder
    radius: 0.02
    height: 0.084
    position: [0.4245, -0.3375, 0.142]
    yaw: 1.455
    on: table
    mass: 0.135
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj24
    shape: box
    size: [0.031, 0.042, 0.069]
    position: [0.386, 0.316, 0.1345]
    yaw: -3.088
    on: table
    mass: 0.175
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj25
    shape: box
    size: [0.04, 0.04, 0.107]
    position: [0.439, -0.2375, 0.1535]
    yaw: 1.291
    on: table
    mass: 0.115
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj26
    shape: cylinder
    radius: 0.013
    height: 0.092
    position: [0.3925, -0.1355, 0.146]
    yaw: 2.979
    on: table
    mass: 0.115
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj27
    shape: cylinder
    radius: 0.0155
    height: 0.096
    position: [0.444, 0.3325, 0.148]
    yaw: -0.921
    on: table
    mass: 0.16
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj28
    shape: box
    size: [0.041, 0.029, 0.089]
    position: [0.4955, -0.0805, 0.1445]
    yaw: -1.382
    on: table
    mass: 0.135
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj29
    shape: box
    size: [0.033, 0.037, 0.091]
    position: [0.43, 0.2795, 0.1455]
    yaw: -1.98
    on: table
    mass: 0.175
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj30
    shape: cylinder
    radius: 0.02
    height: 0.103
    position: [0.4935, 0.167, 0.1515]
    yaw: 1.141
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
