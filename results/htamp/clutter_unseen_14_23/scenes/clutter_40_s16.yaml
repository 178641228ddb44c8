name: clutter_40_s16_v11
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 40 objects, side grasps only; seed 16, variant 11."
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
    height: 0.106
    position: [0.41, -0.03, 0.153]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0165
    height: 0.104
    position: [0.4765, -0.003, 0.152]
    yaw: 0.386
    on: table
    mass: 0.12
    color: [0.95, 0.8, 0.15, 1]
  - name: obj02
    shape: cylinder
    radius: 0.0175
    height: 0.098
    position: [0.4315, 0.0435, 0.149]
    yaw: 1.283
    on: table
    mass: 0.125
    color: [0.2, 0.45, 0.85, 1]
  - name: obj03
    shape: cylinder
    radius: 0.013
    height: 0.114
    position: [0.372, 0.0245, 0.157]
    yaw: 2.181
    on: table
    mass: 0.155
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj04
    shape: box
    size: [0.026, 0.028, 0.114]
    position: [0.342, -0.0255, 0.157]
    yaw: 3.078
    on: table
    mass: 0.16
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj05
    shape: box
    size: [0.029, 0.033, 0.1]
    position: [0.3635, -0.081, 0.15]
    yaw: -2.307185307
    on: table
    mass: 0.13
    color: [0.15, 0.65, 0.3, 1]
  - name: obj06
    shape: cylinder
    radius: 0.014
    height: 0.096
    position: [0.4215, -0.0995, 0.148]
    yaw: -1.409185307
    on: table
    mass: 0.05
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj07
    shape: cylinder
    radius: 0.016
    height: 0.104
    position: [0.474, -0.066, 0.152]
    yaw: -0.5121853072
    on: table
    mass: 0.105
    color: [0.2, 0.7, 0.75, 1]
  - name: obj08
    shape: box
    size: [0.039, 0.028, 0.065]
    position: [0.4775, 0.4535, 0.1325]
    yaw: -2.953
    on: table
    mass: 0.07
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj09
    shape: cylinder
    radius: 0.0185
    height: 0.062
    position: [0.5045, -0.4505, 0.131]
    yaw: -2.913
    on: table
    mass: 0.09
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj10
    shape: box
    size: [0.027, 0.029, 0.073]
    position: [0.4915, 0.4135, 0.1365]
    yaw: -0.099
    on: table
    mass: 0.08
    color: [0.9, 0.55, 0.2, 1]
    features: [small, light]
  - name: obj11
    shape: cylinder
    radius: 0.016
    height: 0.072
    position: [0.472, -0.415, 0.136]
    yaw: -1.794
    on: table
    mass: 0.06
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj12
    shape: box
    size: [0.03, 0.039, 0.068]
    position: [0.4305, 0.4285, 0.134]
    yaw: 0.182
    on: table
    mass: 0.11
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj13
    shape: cylinder
    radius: 0.0135
    height: 0.065
    position: [0.4555, -0.451, 0.1325]
    yaw: -1.061
    on: table
    mass: 0.14
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj14
    shape: box
    size: [0.041, 0.03, 0.062]
    position: [0.336, -0.334, 0.131]
    yaw: 3.012
    on: table
    mass: 0.13
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj15
    shape: cylinder
    radius: 0.014
    height: 0.092
    position: [0.5035, 0.3295, 0.146]
    yaw: 1.119
    on: table
    mass: 0.175
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj16
    shape: box
    size: [0.032, 0.038, 0.117]
    position: [0.3885, 0.1735, 0.1585]
    yaw: 1.447
    on: table
    mass: 0.08
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj17
    shape: cylinder
    radius: 0.02
    height: 0.079
    position: [0.413, 0.312, 0.1395]
    yaw: 0.968
    on: table
    mass: 0.055
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj18
    shape: box
    size: [0.027, 0.039, 0.101]
    position: [0.354, 0.3365, 0.1505]
    yaw: -2.153
    on: table
    mass: 0.2
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj19
    shape: cylinder
    radius: 0.015
    height: 0.082
    position: [0.4755, -0.3175, 0.141]
    yaw: 2.737
    on: table
    mass: 0.155
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj20
    shape: box
    size: [0.04, 0.032, 0.102]
    position: [0.4365, -0.224, 0.151]
    yaw: -0.048
    on: table
    mass: 0.09
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj21
    shape: box
    size: [0.033, 0.027, 0.071]
    position: [0.325, 0.279, 0.1355]
    yaw: -1.715
    on: table
    mass: 0.2
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj22
    shape: box
    size: [0.034, 0.032, 0.07]
    position: [0.322, -0.2595, 0.135]
    yaw: -2.06
    on: table
    mass: 0.05
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj23
    shape: box
    size: [0.031, 0.029, 0.113]
    position: [0.406, -0.3245, 0.1565]
    yaw: 2.943
    on: table
    mass: 0.155
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj24
    shape: box
    size: [0.028, 0.029, 0.062]
    position: [0.4825, 0.225, 0.131]
    yaw: 2.865
    on: table
    mass: 0.16
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj25
    shape: box
    size: [0.039, 0.026, 0.118]
    position: [0.319, 0.234, 0.159]
    yaw: -0.209
    on: table
    mass: 0.1
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj26
    shape: cylinder
    radius: 0.0155
    height: 0.118
    position: [0.4955, -0.154, 0.159]
    yaw: -2.111
    on: table
    mass: 0.185
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj27
    shape: box
    size: [0.025, 0.041, 0.099]
    position: [0.479, 0.0625, 0.1495]
    yaw: -2.682
    on: table
    mass: 0.09
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj28
    shape: box
    size: [0.034, 0.029, 0.116]
    position: [0.2845, 0.319, 0.158]
    yaw: -3.06
    on: table
    mass: 0.09
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj29
    shape: box
    size: [0.031, 0.039, 0.076]
    position: [0.257, -0.333, 0.138]
    yaw: -0.041
    on: table
    mass: 0.075
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj30
    shape: box
    size: [0.035, 0.036, 0.089]
    position: [0.4815, 0.138, 0.1445]
    yaw: -0.356
    on: table
    mass: 0.155
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj31
    shape: box
    size: [0.03, 0.025, 0.069]
    position: [0.4495, 0.277, 0.1345]
    yaw: -1.184
    on: table
    mass: 0.165
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj32
    shape: box
    size: [0.028, 0.028, 0.075]
    position: [0.425, -0.271, 0.1375]
    yaw: -0.605
    on: table
    mass: 0.145
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj33
    shape: cylinder
    radius: 0.0145
    height: 0.097
    position: [0.3855, -0.1815, 0.1485]
    yaw: -0.647
    on: table
    mass: 0.055
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj34
    shape: box
    size: [0.03, 0.025, 0.103]
    position: [0.499, 0.276, 0.1515]
    yaw: 0.382
    on: table
    mass: 0.105
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj35
    shape: box
    size: [0.039, 0.037, 0.117]
    position: [0.429, 0.119, 0.1585]
    yaw: 0.167
    on: table
    mass: 0.055
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj36
    shape: cylinder
    radius: 0.0205
    height: 0.07
    position: [0.4375, -0.172, 0.135]
    yaw: -2.434
    on: table
    mass: 0.15
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj37
    shape: cylinder
    radius: 0.017
    height: 0.101
    position: [0.294, -0.296, 0.1505]
    yaw: 1.372
    on: table
    mass: 0.06
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj38
    shape: cylinder
    radius: 0.0175
    height: 0.07
    position: [0.378, -0.2775, 0.135]
    yaw: 0.892
    on: table
    mass: 0.15
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj39
    shape: cylinder
    radius: 0.0135
    height: 0.092
    position: [0.3695, 0.242, 0.146]
    yaw: 1.368
    on: table
    mass: 0.155
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj40
    shape: box
    size: [0.04, 0.027, 0.101]
    position: [0.368, -0.2165, 0.1505]
    yaw: -0.451
    on: table
    mass: 0.12
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
goal:
  - (holding ?arm red)
