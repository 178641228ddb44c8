name: clutter_25_s20_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 20, variant 1."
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
    radius: 0.019
    height: 0.11
    position: [0.41, 0.024, 0.155]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.033, 0.031, 0.098]
    position: [0.4805, 0.0645, 0.149]
    yaw: 0.52
    on: table
    mass: 0.15
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj02
    shape: cylinder
    radius: 0.015
    height: 0.088
    position: [0.422, 0.102, 0.144]
    yaw: 1.418
    on: table
    mass: 0.11
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj03
    shape: box
    size: [0.035, 0.029, 0.117]
    position: [0.3585, 0.08, 0.1585]
    yaw: 2.315
    on: table
    mass: 0.19
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj04
    shape: box
    size: [0.028, 0.036, 0.11]
    position: [0.339, 0.019, 0.155]
    yaw: -3.070185307
    on: table
    mass: 0.13
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj05
    shape: cylinder
    radius: 0.0165
    height: 0.111
    position: [0.3645, -0.042, 0.1555]
    yaw: -2.172185307
    on: table
    mass: 0.155
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj06
    shape: cylinder
    radius: 0.016
    height: 0.087
    position: [0.4335, -0.053, 0.1435]
    yaw: -1.275185307
    on: table
    mass: 0.165
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj07
    shape: box
    size: [0.033, 0.029, 0.107]
    position: [0.479, -0.0035, 0.1535]
    yaw: -0.3771853072
    on: table
    mass: 0.155
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj08
    shape: cylinder
    radius: 0.0185
    height: 0.062
    position: [0.5145, 0.453, 0.131]
    yaw: -2.359
    on: table
    mass: 0.11
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj09
    shape: cylinder
    radius: 0.019
    height: 0.079
    position: [0.4405, -0.445, 0.1395]
    yaw: -1.361
    on: table
    mass: 0.135
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj10
    shape: cylinder
    radius: 0.0195
    height: 0.065
    position: [0.445, 0.417, 0.1325]
    yaw: 0.099
    on: table
    mass: 0.19
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj11
    shape: cylinder
    radius: 0.0145
    height: 0.07
    position: [0.488, -0.4265, 0.135]
    yaw: -2.176
    on: table
    mass: 0.145
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj12
    shape: box
    size: [0.035, 0.039, 0.09]
    position: [0.4765, -0.263, 0.145]
    yaw: -1.007
    on: table
    mass: 0.19
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj13
    shape: box
    size: [0.033, 0.036, 0.113]
    position: [0.398, 0.26, 0.1565]
    yaw: 0.803
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj14
    shape: cylinder
    radius: 0.017
    height: 0.087
    position: [0.444, -0.2305, 0.1435]
    yaw: -2.954
    on: table
    mass: 0.08
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj15
    shape: box
    size: [0.029, 0.028, 0.069]
    position: [0.4015, 0.169, 0.1345]
    yaw: -2.842
    on: table
    mass: 0.11
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj16
    shape: cylinder
    radius: 0.0155
    height: 0.095
    position: [0.2475, 0.318, 0.1475]
    yaw: 0.117
    on: table
    mass: 0.13
    color: [0.6, 0.6, 0.6, 1]
  - name: obj17
    shape: cylinder
    radius: 0.019
    height: 0.088
    position: [0.3905, -0.282, 0.144]
    yaw: 2.45
    on: table
    mass: 0.08
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj18
    shape: box
    size: [0.039, 0.036, 0.093]
    position: [0.4565, 0.2385, 0.1465]
    yaw: 0.647
    on: table
    mass: 0.055
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj19
    shape: cylinder
    radius: 0.0135
    height: 0.065
    position: [0.504, 0.104, 0.1325]
    yaw: -1.333
    on: table
    mass: 0.115
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj20
    shape: box
    size: [0.029, 0.039, 0.096]
    position: [0.4375, -0.329, 0.148]
    yaw: -2.516
    on: table
    mass: 0.105
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj21
    shape: box
    size: [0.042, 0.036, 0.065]
    position: [0.486, 0.3, 0.1325]
    yaw: 3.031
    on: table
    mass: 0.08
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj22
    shape: box
    size: [0.033, 0.035, 0.111]
    position: [0.356, 0.299, 0.1555]
    yaw: -0.347
    on: table
    mass: 0.17
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj23
    shape: box
    size: [0.029, 0.041, 0.089]
    position: [0.3335, 0.2265, 0.1445]
    yaw: -2.692
    on: table
    mass: 0.18
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj24
    shape: box
    size: [0.033, 0.032, 0.072]
    position: [0.301, -0.283, 0.136]
    yaw: -0.457
    on: table
    mass: 0.2
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj25
    shape: cylinder
    radius: 0.017
    height: 0.081
    position: [0.4535, -0.131, 0.1405]
    yaw: 1.033
    on: table
    mass: 0.15
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
goal:
  - (holding ?arm red)
