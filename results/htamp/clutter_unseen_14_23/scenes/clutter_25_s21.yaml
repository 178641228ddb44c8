name: clutter_25_s21_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 21, variant 1."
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
    height: 0.103
    position: [0.416, 0.026, 0.1515]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.031, 0.028, 0.096]
    position: [0.4885, 0.037, 0.148]
    yaw: 0.151
    on: table
    mass: 0.135
    color: [0.6, 0.6, 0.6, 1]
  - name: obj02
    shape: box
    size: [0.026, 0.031, 0.117]
    position: [0.4515, 0.0875, 0.1585]
    yaw: 1.049
    on: table
    mass: 0.105
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj03
    shape: box
    size: [0.029, 0.03, 0.089]
    position: [0.3915, 0.0885, 0.1445]
    yaw: 1.947
    on: table
    mass: 0.08
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj04
    shape: cylinder
    radius: 0.014
    height: 0.107
    position: [0.3515, 0.046, 0.1535]
    yaw: 2.844
    on: table
    mass: 0.105
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj05
    shape: cylinder
    radius: 0.013
    height: 0.105
    position: [0.3575, -0.014, 0.1525]
    yaw: -2.541185307
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj06
    shape: cylinder
    radius: 0.015
    height: 0.113
    position: [0.411, -0.044, 0.1565]
    yaw: -1.644185307
    on: table
    mass: 0.105
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj07
    shape: box
    size: [0.034, 0.036, 0.112]
    position: [0.4665, -0.021, 0.156]
    yaw: -0.7461853072
    on: table
    mass: 0.105
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj08
    shape: box
    size: [0.026, 0.035, 0.076]
    position: [0.4735, 0.4535, 0.138]
    yaw: 0.204
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj09
    shape: cylinder
    radius: 0.019
    height: 0.064
    position: [0.4995, -0.4355, 0.132]
    yaw: 2.925
    on: table
    mass: 0.115
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj10
    shape: box
    size: [0.032, 0.034, 0.065]
    position: [0.4185, 0.442, 0.1325]
    yaw: -1.573
    on: table
    mass: 0.19
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj11
    shape: box
    size: [0.027, 0.029, 0.069]
    position: [0.453, -0.4195, 0.1345]
    yaw: 1.191
    on: table
    mass: 0.055
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj12
    shape: box
    size: [0.04, 0.035, 0.105]
    position: [0.404, -0.1095, 0.1525]
    yaw: 0.531
    on: table
    mass: 0.145
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj13
    shape: box
    size: [0.035, 0.026, 0.111]
    position: [0.454, 0.337, 0.1555]
    yaw: 1.348
    on: table
    mass: 0.17
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj14
    shape: box
    size: [0.034, 0.034, 0.1]
    position: [0.393, -0.295, 0.15]
    yaw: 0.063
    on: table
    mass: 0.125
    color: [0.95, 0.8, 0.15, 1]
  - name: obj15
    shape: cylinder
    radius: 0.0165
    height: 0.095
    position: [0.349, -0.2005, 0.1475]
    yaw: 0.316
    on: table
    mass: 0.135
    color: [0.45, 0.3, 0.2, 1]
  - name: obj16
    shape: cylinder
    radius: 0.018
    height: 0.113
    position: [0.326, -0.133, 0.1565]
    yaw: -2.053
    on: table
    mass: 0.1
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj17
    shape: box
    size: [0.037, 0.029, 0.064]
    position: [0.4595, -0.306, 0.132]
    yaw: -0.792
    on: table
    mass: 0.145
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj18
    shape: box
    size: [0.032, 0.027, 0.094]
    position: [0.405, -0.2225, 0.147]
    yaw: 0.672
    on: table
    mass: 0.185
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj19
    shape: box
    size: [0.029, 0.027, 0.087]
    position: [0.3185, -0.341, 0.1435]
    yaw: 1.976
    on: table
    mass: 0.085
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj20
    shape: cylinder
    radius: 0.0135
    height: 0.069
    position: [0.4365, 0.226, 0.1345]
    yaw: 1.442
    on: table
    mass: 0.185
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj21
    shape: cylinder
    radius: 0.0185
    height: 0.077
    position: [0.319, -0.284, 0.1385]
    yaw: -1.251
    on: table
    mass: 0.07
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj22
    shape: cylinder
    radius: 0.021
    height: 0.11
    position: [0.3975, 0.316, 0.155]
    yaw: -1.837
    on: table
    mass: 0.08
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj23
    shape: box
    size: [0.035, 0.026, 0.081]
    position: [0.2595, 0.307, 0.1405]
    yaw: -0.121
    on: table
    mass: 0.195
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj24
    shape: box
    size: [0.026, 0.041, 0.073]
    position: [0.486, 0.13, 0.1365]
    yaw: -2.248
    on: table
    mass: 0.195
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj25
    shape: cylinder
    radius: 0.021
    height: 0.088
    position: [0.4875, 0.2735, 0.144]
    yaw: -0.753
    on: table
    mass: 0.12
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
goal:
  - (holding ?arm red)
