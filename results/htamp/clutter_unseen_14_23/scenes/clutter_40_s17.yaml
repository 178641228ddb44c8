name: clutter_40_s17_v9
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 40 objects, side grasps only; seed 17, variant 9."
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
    height: 0.102
    position: [0.383, -0.022, 0.151]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.017
    height: 0.091
    position: [0.463, -0.0135, 0.1455]
    yaw: 0.108
    on: table
    mass: 0.115
    color: [0.45, 0.3, 0.2, 1]
  - name: obj02
    shape: box
    size: [0.025, 0.033, 0.114]
    position: [0.4225, 0.04, 0.157]
    yaw: 1.005
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj03
    shape: box
    size: [0.03, 0.035, 0.102]
    position: [0.359, 0.048, 0.151]
    yaw: 1.903
    on: table
    mass: 0.155
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj04
    shape: cylinder
    radius: 0.015
    height: 0.115
    position: [0.3135, 0.0025, 0.1575]
    yaw: 2.8
    on: table
    mass: 0.2
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj05
    shape: box
    size: [0.028, 0.028, 0.117]
    position: [0.3175, -0.0625, 0.1585]
    yaw: -2.585185307
    on: table
    mass: 0.14
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj06
    shape: cylinder
    radius: 0.0155
    height: 0.107
    position: [0.374, -0.0975, 0.1535]
    yaw: -1.687185307
    on: table
    mass: 0.065
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj07
    shape: cylinder
    radius: 0.014
    height: 0.09
    position: [0.4375, -0.077, 0.145]
    yaw: -0.7901853072
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj08
    shape: cylinder
    radius: 0.015
    height: 0.065
    position: [0.469, 0.447, 0.1325]
    yaw: -0.532
    on: table
    mass: 0.075
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj09
    shape: box
    size: [0.034, 0.036, 0.071]
    position: [0.4335, -0.446, 0.1355]
    yaw: -0.589
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj10
    shape: box
    size: [0.04, 0.03, 0.069]
    position: [0.5145, 0.4235, 0.1345]
    yaw: -0.234
    on: table
    mass: 0.065
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj11
    shape: box
    size: [0.039, 0.035, 0.062]
    position: [0.498, -0.437, 0.131]
    yaw: 0.85
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj12
    shape: box
    size: [0.029, 0.033, 0.077]
    position: [0.423, 0.4255, 0.1385]
    yaw: 1.464
    on: table
    mass: 0.145
    color: [0.2, 0.7, 0.75, 1]
  - name: obj13
    shape: cylinder
    radius: 0.016
    height: 0.063
    position: [0.462, -0.4115, 0.1315]
    yaw: -1.735
    on: table
    mass: 0.15
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj14
    shape: cylinder
    radius: 0.021
    height: 0.076
    position: [0.3255, -0.272, 0.138]
    yaw: 0.905
    on: table
    mass: 0.14
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj15
    shape: box
    size: [0.028, 0.025, 0.107]
    position: [0.4195, 0.293, 0.1535]
    yaw: 0.283
    on: table
    mass: 0.17
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj16
    shape: cylinder
    radius: 0.0155
    height: 0.118
    position: [0.4245, -0.3095, 0.159]
    yaw: -1.028
    on: table
    mass: 0.08
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj17
    shape: cylinder
    radius: 0.0205
    height: 0.068
    position: [0.4965, 0.3055, 0.134]
    yaw: -2.96
    on: table
    mass: 0.11
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj18
    shape: box
    size: [0.042, 0.039, 0.073]
    position: [0.4665, 0.1595, 0.1365]
    yaw: 1.609
    on: table
    mass: 0.095
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj19
    shape: cylinder
    radius: 0.013
    height: 0.063
    position: [0.453, -0.1175, 0.1315]
    yaw: 2.222
    on: table
    mass: 0.06
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj20
    shape: cylinder
    radius: 0.019
    height: 0.088
    position: [0.3945, -0.161, 0.144]
    yaw: -2.566
    on: table
    mass: 0.12
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj21
    shape: box
    size: [0.033, 0.037, 0.098]
    position: [0.4935, -0.29, 0.149]
    yaw: 1.127
    on: table
    mass: 0.155
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj22
    shape: box
    size: [0.041, 0.032, 0.107]
    position: [0.4175, 0.218, 0.1535]
    yaw: -2.814
    on: table
    mass: 0.11
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj23
    shape: cylinder
    radius: 0.017
    height: 0.115
    position: [0.2805, -0.3145, 0.1575]
    yaw: -2.866
    on: table
    mass: 0.185
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj24
    shape: cylinder
    radius: 0.015
    height: 0.108
    position: [0.34, -0.3235, 0.154]
    yaw: 2.624
    on: table
    mass: 0.065
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj25
    shape: cylinder
    radius: 0.014
    height: 0.102
    position: [0.323, -0.1875, 0.151]
    yaw: -1.734
    on: table
    mass: 0.115
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj26
    shape: cylinder
    radius: 0.0145
    height: 0.115
    position: [0.2665, 0.2905, 0.1575]
    yaw: 1.343
    on: table
    mass: 0.175
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj27
    shape: cylinder
    radius: 0.02
    height: 0.07
    position: [0.4065, -0.246, 0.135]
    yaw: -1.77
    on: table
    mass: 0.185
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj28
    shape: cylinder
    radius: 0.0195
    height: 0.081
    position: [0.4835, -0.224, 0.1405]
    yaw: 2.467
    on: table
    mass: 0.18
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj29
    shape: box
    size: [0.03, 0.034, 0.113]
    position: [0.494, 0.0235, 0.1565]
    yaw: 2.247
    on: table
    mass: 0.05
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj30
    shape: box
    size: [0.027, 0.028, 0.062]
    position: [0.28, -0.247, 0.131]
    yaw: -2.173
    on: table
    mass: 0.155
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj31
    shape: cylinder
    radius: 0.018
    height: 0.068
    position: [0.4665, 0.2265, 0.134]
    yaw: -0.932
    on: table
    mass: 0.195
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj32
    shape: box
    size: [0.037, 0.03, 0.108]
    position: [0.461, -0.1775, 0.154]
    yaw: 0.026
    on: table
    mass: 0.175
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj33
    shape: cylinder
    radius: 0.0185
    height: 0.061
    position: [0.3295, 0.3015, 0.1305]
    yaw: 1.356
    on: table
    mass: 0.08
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj34
    shape: box
    size: [0.038, 0.035, 0.091]
    position: [0.271, 0.3365, 0.1455]
    yaw: -0.074
    on: table
    mass: 0.135
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj35
    shape: cylinder
    radius: 0.0205
    height: 0.111
    position: [0.4755, -0.3355, 0.1555]
    yaw: 2.334
    on: table
    mass: 0.16
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj36
    shape: cylinder
    radius: 0.014
    height: 0.067
    position: [0.4185, 0.1245, 0.1335]
    yaw: 1.265
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj37
    shape: cylinder
    radius: 0.0185
    height: 0.11
    position: [0.2815, -0.198, 0.155]
    yaw: -1.555
    on: table
    mass: 0.175
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj38
    shape: cylinder
    radius: 0.014
    height: 0.069
    position: [0.4595, 0.1085, 0.1345]
    yaw: -2.816
    on: table
    mass: 0.165
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj39
    shape: cylinder
    radius: 0.0185
    height: 0.115
    position: [0.353, -0.2255, 0.1575]
    yaw: -1.55
    on: table
    mass: 0.155
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj40
    shape: cylinder
    radius: 0.019
    height: 0.075
    position: [0.3505, -0.137, 0.1375]
    yaw: 0.892
    on: table
    mass: 0.145
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
goal:
  - (holding ?arm red)
