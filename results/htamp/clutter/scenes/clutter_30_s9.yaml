name: clutter_30_s9_v9
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 9, variant 9."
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
    radius: 0.02
    height: 0.104
    position: [0.393, -0.024, 0.152]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.026, 0.035, 0.091]
    position: [0.46, 0.007, 0.1455]
    yaw: 0.433
    on: table
    mass: 0.08
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj02
    shape: cylinder
    radius: 0.0175
    height: 0.113
    position: [0.411, 0.05, 0.1565]
    yaw: 1.331
    on: table
    mass: 0.135
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj03
    shape: cylinder
    radius: 0.015
    height: 0.12
    position: [0.345, 0.038, 0.16]
    yaw: 2.229
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj04
    shape: box
    size: [0.035, 0.032, 0.108]
    position: [0.314, -0.023, 0.154]
    yaw: 3.126
    on: table
    mass: 0.16
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj05
    shape: box
    size: [0.035, 0.031, 0.118]
    position: [0.342, -0.086, 0.159]
    yaw: -2.259185307
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj06
    shape: box
    size: [0.032, 0.036, 0.092]
    position: [0.4085, -0.0985, 0.146]
    yaw: -1.362185307
    on: table
    mass: 0.095
    color: [0.55, 0.35, 0.75, 1]
  - name: obj07
    shape: box
    size: [0.029, 0.033, 0.115]
    position: [0.461, -0.058, 0.1575]
    yaw: -0.4641853072
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj08
    shape: cylinder
    radius: 0.017
    height: 0.062
    position: [0.4765, 0.442, 0.131]
    yaw: -1.575
    on: table
    mass: 0.095
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj09
    shape: box
    size: [0.032, 0.036, 0.072]
    position: [0.4245, -0.4335, 0.136]
    yaw: 2.659
    on: table
    mass: 0.11
    color: [0.55, 0.35, 0.75, 1]
  - name: obj10
    shape: box
    size: [0.037, 0.034, 0.072]
    position: [0.43, 0.453, 0.136]
    yaw: 3.064
    on: table
    mass: 0.07
    color: [0.6, 0.6, 0.6, 1]
    features: [light]
  - name: obj11
    shape: box
    size: [0.032, 0.038, 0.068]
    position: [0.509, -0.4485, 0.134]
    yaw: 0.28
    on: table
    mass: 0.105
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj12
    shape: cylinder
    radius: 0.0175
    height: 0.067
    position: [0.5225, 0.42, 0.1335]
    yaw: 1.975
    on: table
    mass: 0.18
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj13
    shape: cylinder
    radius: 0.014
    height: 0.069
    position: [0.4695, -0.458, 0.1345]
    yaw: -1.629
    on: table
    mass: 0.165
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj14
    shape: box
    size: [0.026, 0.033, 0.115]
    position: [0.387, 0.3, 0.1575]
    yaw: -1.57
    on: table
    mass: 0.125
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj15
    shape: cylinder
    radius: 0.0155
    height: 0.094
    position: [0.4735, 0.0595, 0.147]
    yaw: -2.668
    on: table
    mass: 0.165
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj16
    shape: cylinder
    radius: 0.014
    height: 0.079
    position: [0.39, 0.226, 0.1395]
    yaw: 1.735
    on: table
    mass: 0.1
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj17
    shape: box
    size: [0.028, 0.033, 0.116]
    position: [0.4415, 0.1375, 0.158]
    yaw: -1.624
    on: table
    mass: 0.165
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj18
    shape: box
    size: [0.032, 0.036, 0.119]
    position: [0.404, -0.1625, 0.1595]
    yaw: -0.346
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj19
    shape: box
    size: [0.041, 0.033, 0.096]
    position: [0.359, -0.2925, 0.148]
    yaw: 2.17
    on: table
    mass: 0.155
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj20
    shape: cylinder
    radius: 0.0165
    height: 0.091
    position: [0.475, -0.2035, 0.1455]
    yaw: 1.909
    on: table
    mass: 0.195
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj21
    shape: box
    size: [0.039, 0.029, 0.114]
    position: [0.3065, 0.3055, 0.157]
    yaw: -2.786
    on: table
    mass: 0.07
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj22
    shape: box
    size: [0.03, 0.041, 0.11]
    position: [0.46, 0.2325, 0.155]
    yaw: -2.208
    on: table
    mass: 0.165
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj23
    shape: cylinder
    radius: 0.0125
    height: 0.061
    position: [0.4675, -0.302, 0.1305]
    yaw: 1.433
    on: table
    mass: 0.07
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj24
    shape: cylinder
    radius: 0.0205
    height: 0.096
    position: [0.425, -0.335, 0.148]
    yaw: 3.021
    on: table
    mass: 0.075
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj25
    shape: cylinder
    radius: 0.0205
    height: 0.068
    position: [0.328, 0.183, 0.134]
    yaw: 1.565
    on: table
    mass: 0.08
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj26
    shape: box
    size: [0.038, 0.028, 0.079]
    position: [0.354, -0.22, 0.1395]
    yaw: -3.003
    on: table
    mass: 0.05
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj27
    shape: box
    size: [0.035, 0.025, 0.075]
    position: [0.237, -0.3095, 0.1375]
    yaw: -1.739
    on: table
    mass: 0.115
    color: [0.55, 0.35, 0.75, 1]
  - name: obj28
    shape: box
    size: [0.03, 0.03, 0.089]
    position: [0.485, 0.165, 0.1445]
    yaw: -1.304
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj29
    shape: box
    size: [0.037, 0.037, 0.118]
    position: [0.38, 0.137, 0.159]
    yaw: 3.053
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj30
    shape: box
    size: [0.037, 0.037, 0.119]
    position: [0.455, 0.3285, 0.1595]
    yaw: 1.581
    on: table
    mass: 0.13
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
goal:
  - (holding ?arm red)
