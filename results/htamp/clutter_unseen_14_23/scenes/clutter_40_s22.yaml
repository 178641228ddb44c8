name: clutter_40_s22_v19
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 40 objects, side grasps only; seed 22, variant 19."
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
    height: 0.106
    position: [0.387, -0.012, 0.153]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.026, 0.034, 0.102]
    position: [0.458, 0.008, 0.151]
    yaw: 0.278
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj02
    shape: box
    size: [0.026, 0.034, 0.105]
    position: [0.4155, 0.0565, 0.1525]
    yaw: 1.175
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
  - name: obj03
    shape: cylinder
    radius: 0.016
    height: 0.087
    position: [0.35, 0.056, 0.1435]
    yaw: 2.073
    on: table
    mass: 0.125
    color: [0.2, 0.45, 0.85, 1]
  - name: obj04
    shape: cylinder
    radius: 0.015
    height: 0.102
    position: [0.317, 0, 0.151]
    yaw: 2.971
    on: table
    mass: 0.185
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj05
    shape: box
    size: [0.035, 0.032, 0.107]
    position: [0.327, -0.0655, 0.1535]
    yaw: -2.415185307
    on: table
    mass: 0.185
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj06
    shape: cylinder
    radius: 0.0165
    height: 0.087
    position: [0.391, -0.087, 0.1435]
    yaw: -1.517185307
    on: table
    mass: 0.11
    color: [0.6, 0.6, 0.6, 1]
  - name: obj07
    shape: box
    size: [0.033, 0.034, 0.117]
    position: [0.4465, -0.0545, 0.1585]
    yaw: -0.6201853072
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj08
    shape: box
    size: [0.036, 0.025, 0.072]
    position: [0.506, 0.4235, 0.136]
    yaw: -1.197
    on: table
    mass: 0.195
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj09
    shape: cylinder
    radius: 0.0155
    height: 0.062
    position: [0.477, -0.443, 0.131]
    yaw: 1.041
    on: table
    mass: 0.15
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.015
    height: 0.078
    position: [0.4395, 0.4545, 0.139]
    yaw: 1.352
    on: table
    mass: 0.155
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj11
    shape: cylinder
    radius: 0.0185
    height: 0.064
    position: [0.421, -0.435, 0.132]
    yaw: -2.902
    on: table
    mass: 0.155
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj12
    shape: box
    size: [0.03, 0.029, 0.068]
    position: [0.465, 0.4195, 0.134]
    yaw: 0.196
    on: table
    mass: 0.135
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj13
    shape: cylinder
    radius: 0.014
    height: 0.074
    position: [0.456, -0.409, 0.137]
    yaw: -1.577
    on: table
    mass: 0.185
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj14
    shape: box
    size: [0.026, 0.04, 0.117]
    position: [0.2985, -0.321, 0.1585]
    yaw: 2.689
    on: table
    mass: 0.19
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj15
    shape: cylinder
    radius: 0.0155
    height: 0.118
    position: [0.476, 0.089, 0.159]
    yaw: 0.881
    on: table
    mass: 0.185
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj16
    shape: box
    size: [0.039, 0.029, 0.104]
    position: [0.37, 0.3165, 0.152]
    yaw: 3.014
    on: table
    mass: 0.2
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj17
    shape: cylinder
    radius: 0.017
    height: 0.112
    position: [0.3845, 0.176, 0.156]
    yaw: -2.831
    on: table
    mass: 0.145
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj18
    shape: cylinder
    radius: 0.0135
    height: 0.098
    position: [0.438, -0.294, 0.149]
    yaw: -2.453
    on: table
    mass: 0.185
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj19
    shape: box
    size: [0.041, 0.034, 0.116]
    position: [0.431, -0.1185, 0.158]
    yaw: 0.983
    on: table
    mass: 0.115
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj20
    shape: box
    size: [0.03, 0.027, 0.07]
    position: [0.2775, -0.2725, 0.135]
    yaw: -1.901
    on: table
    mass: 0.09
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj21
    shape: box
    size: [0.041, 0.029, 0.097]
    position: [0.3835, -0.212, 0.1485]
    yaw: -2.903
    on: table
    mass: 0.085
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj22
    shape: box
    size: [0.039, 0.039, 0.063]
    position: [0.4905, -0.249, 0.1315]
    yaw: -2.56
    on: table
    mass: 0.165
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj23
    shape: box
    size: [0.027, 0.037, 0.069]
    position: [0.3825, 0.2605, 0.1345]
    yaw: 1.363
    on: table
    mass: 0.195
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj24
    shape: cylinder
    radius: 0.014
    height: 0.078
    position: [0.425, 0.1235, 0.139]
    yaw: -2.794
    on: table
    mass: 0.11
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj25
    shape: box
    size: [0.034, 0.031, 0.118]
    position: [0.482, 0.257, 0.159]
    yaw: 2.141
    on: table
    mass: 0.07
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj26
    shape: box
    size: [0.027, 0.03, 0.118]
    position: [0.4915, -0.314, 0.159]
    yaw: -1.513
    on: table
    mass: 0.2
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj27
    shape: box
    size: [0.028, 0.04, 0.077]
    position: [0.423, 0.2085, 0.1385]
    yaw: 2.252
    on: table
    mass: 0.065
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj28
    shape: cylinder
    radius: 0.0175
    height: 0.085
    position: [0.4635, 0.327, 0.1425]
    yaw: -2.765
    on: table
    mass: 0.15
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj29
    shape: cylinder
    radius: 0.019
    height: 0.116
    position: [0.3205, 0.34, 0.158]
    yaw: -0.791
    on: table
    mass: 0.115
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj30
    shape: cylinder
    radius: 0.019
    height: 0.09
    position: [0.355, -0.1635, 0.145]
    yaw: -0.032
    on: table
    mass: 0.115
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj31
    shape: cylinder
    radius: 0.021
    height: 0.076
    position: [0.4785, -0.159, 0.138]
    yaw: 1.231
    on: table
    mass: 0.085
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj32
    shape: cylinder
    radius: 0.02
    height: 0.069
    position: [0.249, 0.3235, 0.1345]
    yaw: 0.053
    on: table
    mass: 0.165
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj33
    shape: box
    size: [0.027, 0.034, 0.07]
    position: [0.32, -0.202, 0.135]
    yaw: 2.179
    on: table
    mass: 0.145
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj34
    shape: cylinder
    radius: 0.0195
    height: 0.063
    position: [0.4735, 0.17, 0.1315]
    yaw: -0.416
    on: table
    mass: 0.135
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj35
    shape: cylinder
    radius: 0.0155
    height: 0.118
    position: [0.3485, -0.2885, 0.159]
    yaw: -2.988
    on: table
    mass: 0.05
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj36
    shape: box
    size: [0.037, 0.039, 0.077]
    position: [0.386, -0.328, 0.1385]
    yaw: 0.045
    on: table
    mass: 0.17
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj37
    shape: cylinder
    radius: 0.017
    height: 0.073
    position: [0.3045, 0.2945, 0.1365]
    yaw: -1.117
    on: table
    mass: 0.18
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj38
    shape: cylinder
    radius: 0.0165
    height: 0.115
    position: [0.336, 0.227, 0.1575]
    yaw: 0.235
    on: table
    mass: 0.14
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj39
    shape: box
    size: [0.035, 0.033, 0.063]
    position: [0.4455, -0.202, 0.1315]
    yaw: -0.413
    on: table
    mass: 0.105
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj40
    shape: box
    size: [0.03, 0.035, 0.082]
    position: [0.4895, 0.0405, 0.141]
    yaw: -2.422
    on: table
    mass: 0.175
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
goal:
  - (holding ?arm red)
