name: clutter_30_s6_v9
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 6, variant 9."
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
    height: 0.104
    position: [0.405, -0.025, 0.152]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0165
    height: 0.109
    position: [0.467, 0.019, 0.1545]
    yaw: 0.617
    on: table
    mass: 0.15
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj02
    shape: cylinder
    radius: 0.013
    height: 0.1
    position: [0.4095, 0.052, 0.15]
    yaw: 1.515
    on: table
    mass: 0.12
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj03
    shape: cylinder
    radius: 0.0175
    height: 0.11
    position: [0.348, 0.026, 0.155]
    yaw: 2.412
    on: table
    mass: 0.055
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj04
    shape: box
    size: [0.032, 0.036, 0.113]
    position: [0.3315, -0.0375, 0.1565]
    yaw: -2.973185307
    on: table
    mass: 0.13
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj05
    shape: box
    size: [0.033, 0.032, 0.092]
    position: [0.368, -0.092, 0.146]
    yaw: -2.076185307
    on: table
    mass: 0.075
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj06
    shape: cylinder
    radius: 0.0165
    height: 0.094
    position: [0.4345, -0.096, 0.147]
    yaw: -1.178185307
    on: table
    mass: 0.05
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj07
    shape: cylinder
    radius: 0.013
    height: 0.113
    position: [0.4785, -0.046, 0.1565]
    yaw: -0.2801853072
    on: table
    mass: 0.11
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj08
    shape: box
    size: [0.041, 0.032, 0.064]
    position: [0.459, 0.436, 0.132]
    yaw: -2.122
    on: table
    mass: 0.07
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj09
    shape: box
    size: [0.041, 0.036, 0.075]
    position: [0.4665, -0.4415, 0.1375]
    yaw: -0.682
    on: table
    mass: 0.065
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj10
    shape: box
    size: [0.037, 0.029, 0.078]
    position: [0.5095, 0.438, 0.139]
    yaw: -1.679
    on: table
    mass: 0.195
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj11
    shape: box
    size: [0.032, 0.034, 0.076]
    position: [0.5165, -0.417, 0.138]
    yaw: 2.875
    on: table
    mass: 0.12
    color: [0.15, 0.65, 0.3, 1]
  - name: obj12
    shape: cylinder
    radius: 0.018
    height: 0.064
    position: [0.4185, 0.4545, 0.132]
    yaw: -0.766
    on: table
    mass: 0.075
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj13
    shape: box
    size: [0.03, 0.029, 0.069]
    position: [0.4165, -0.4185, 0.1345]
    yaw: -3.127
    on: table
    mass: 0.065
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj14
    shape: box
    size: [0.031, 0.038, 0.104]
    position: [0.438, 0.1435, 0.152]
    yaw: 0.668
    on: table
    mass: 0.19
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj15
    shape: box
    size: [0.03, 0.033, 0.065]
    position: [0.4405, -0.1885, 0.1325]
    yaw: 2.457
    on: table
    mass: 0.135
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj16
    shape: cylinder
    radius: 0.0165
    height: 0.066
    position: [0.344, -0.3385, 0.133]
    yaw: -1.57
    on: table
    mass: 0.09
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj17
    shape: box
    size: [0.036, 0.028, 0.107]
    position: [0.3215, 0.1545, 0.1535]
    yaw: -2.465
    on: table
    mass: 0.12
    color: [0.55, 0.35, 0.75, 1]
  - name: obj18
    shape: cylinder
    radius: 0.018
    height: 0.104
    position: [0.383, 0.265, 0.152]
    yaw: 2.517
    on: table
    mass: 0.14
    color: [0.55, 0.35, 0.75, 1]
  - name: obj19
    shape: cylinder
    radius: 0.0175
    height: 0.089
    position: [0.4765, 0.102, 0.1445]
    yaw: -2.466
    on: table
    mass: 0.11
    color: [0.45, 0.3, 0.2, 1]
  - name: obj20
    shape: cylinder
    radius: 0.0135
    height: 0.07
    position: [0.466, -0.2225, 0.135]
    yaw: 2.665
    on: table
    mass: 0.17
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj21
    shape: cylinder
    radius: 0.015
    height: 0.064
    position: [0.3415, 0.2375, 0.132]
    yaw: -2.507
    on: table
    mass: 0.17
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj22
    shape: cylinder
    radius: 0.0125
    height: 0.12
    position: [0.41, -0.3345, 0.16]
    yaw: 0.702
    on: table
    mass: 0.085
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj23
    shape: box
    size: [0.039, 0.034, 0.081]
    position: [0.258, 0.316, 0.1405]
    yaw: 1.452
    on: table
    mass: 0.055
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj24
    shape: cylinder
    radius: 0.014
    height: 0.088
    position: [0.356, 0.318, 0.144]
    yaw: 2.495
    on: table
    mass: 0.105
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj25
    shape: box
    size: [0.03, 0.034, 0.092]
    position: [0.4325, 0.225, 0.146]
    yaw: -3.129
    on: table
    mass: 0.14
    color: [0.2, 0.45, 0.85, 1]
  - name: obj26
    shape: box
    size: [0.038, 0.026, 0.098]
    position: [0.397, -0.2505, 0.149]
    yaw: 2.675
    on: table
    mass: 0.155
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj27
    shape: box
    size: [0.038, 0.029, 0.071]
    position: [0.494, 0.2005, 0.1355]
    yaw: 1.901
    on: table
    mass: 0.16
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj28
    shape: cylinder
    radius: 0.0135
    height: 0.089
    position: [0.38, 0.1825, 0.1445]
    yaw: -0.32
    on: table
    mass: 0.16
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj29
    shape: cylinder
    radius: 0.0175
    height: 0.08
    position: [0.458, 0.3325, 0.14]
    yaw: -2.398
    on: table
    mass: 0.06
    color: [0.6, 0.6, 0.6, 1]
    features: [light]
  - name: obj30
    shape: box
    size: [0.034, 0.028, 0.095]
    position: [0.499, -0.316, 0.1475]
    yaw: 1.111
    on: table
    mass: 0.065
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
goal:
  - (holding ?arm red)
