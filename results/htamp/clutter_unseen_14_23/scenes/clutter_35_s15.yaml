name: clutter_35_s15_v37
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 15, variant 37."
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
    height: 0.101
    position: [0.396, 0.011, 0.1505]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.027, 0.026, 0.118]
    position: [0.455, 0.043, 0.159]
    yaw: 0.496
    on: table
    mass: 0.14
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj02
    shape: box
    size: [0.029, 0.028, 0.099]
    position: [0.4085, 0.08, 0.1495]
    yaw: 1.393
    on: table
    mass: 0.095
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj03
    shape: box
    size: [0.033, 0.033, 0.089]
    position: [0.3495, 0.064, 0.1445]
    yaw: 2.291
    on: table
    mass: 0.185
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj04
    shape: cylinder
    radius: 0.013
    height: 0.109
    position: [0.3255, 0.0075, 0.1545]
    yaw: -3.095185307
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj05
    shape: box
    size: [0.032, 0.028, 0.104]
    position: [0.3565, -0.044, 0.152]
    yaw: -2.197185307
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
  - name: obj06
    shape: cylinder
    radius: 0.014
    height: 0.091
    position: [0.4135, -0.0525, 0.1455]
    yaw: -1.299185307
    on: table
    mass: 0.18
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj07
    shape: box
    size: [0.029, 0.03, 0.095]
    position: [0.464, -0.018, 0.1475]
    yaw: -0.4021853072
    on: table
    mass: 0.155
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj08
    shape: box
    size: [0.025, 0.029, 0.073]
    position: [0.472, 0.4295, 0.1365]
    yaw: -1.246
    on: table
    mass: 0.08
    color: [0.9, 0.55, 0.2, 1]
    features: [small, light]
  - name: obj09
    shape: box
    size: [0.026, 0.026, 0.071]
    position: [0.4815, -0.431, 0.1355]
    yaw: 1.309
    on: table
    mass: 0.125
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj10
    shape: box
    size: [0.028, 0.039, 0.071]
    position: [0.427, 0.4195, 0.1355]
    yaw: 0.209
    on: table
    mass: 0.165
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj11
    shape: cylinder
    radius: 0.0165
    height: 0.076
    position: [0.52, -0.4505, 0.138]
    yaw: -2.773
    on: table
    mass: 0.14
    color: [0.2, 0.7, 0.75, 1]
  - name: obj12
    shape: box
    size: [0.031, 0.036, 0.064]
    position: [0.5165, 0.4505, 0.132]
    yaw: -2.499
    on: table
    mass: 0.195
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj13
    shape: box
    size: [0.028, 0.03, 0.076]
    position: [0.4345, -0.4545, 0.138]
    yaw: 1.945
    on: table
    mass: 0.165
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj14
    shape: cylinder
    radius: 0.0135
    height: 0.105
    position: [0.483, -0.2135, 0.1525]
    yaw: 0.072
    on: table
    mass: 0.05
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj15
    shape: cylinder
    radius: 0.0125
    height: 0.074
    position: [0.3015, -0.277, 0.137]
    yaw: 0.675
    on: table
    mass: 0.115
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj16
    shape: cylinder
    radius: 0.021
    height: 0.07
    position: [0.3525, -0.2415, 0.135]
    yaw: 2.187
    on: table
    mass: 0.1
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj17
    shape: box
    size: [0.029, 0.037, 0.107]
    position: [0.486, 0.2195, 0.1535]
    yaw: -0.485
    on: table
    mass: 0.07
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj18
    shape: cylinder
    radius: 0.014
    height: 0.066
    position: [0.4035, 0.2545, 0.133]
    yaw: 0.95
    on: table
    mass: 0.115
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj19
    shape: cylinder
    radius: 0.017
    height: 0.085
    position: [0.493, 0.104, 0.1425]
    yaw: 0.978
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj20
    shape: box
    size: [0.04, 0.04, 0.109]
    position: [0.376, 0.1735, 0.1545]
    yaw: -1.679
    on: table
    mass: 0.1
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj21
    shape: box
    size: [0.036, 0.032, 0.07]
    position: [0.418, -0.2005, 0.135]
    yaw: 2.328
    on: table
    mass: 0.12
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj22
    shape: cylinder
    radius: 0.0145
    height: 0.102
    position: [0.4975, 0.033, 0.151]
    yaw: 0.917
    on: table
    mass: 0.155
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj23
    shape: box
    size: [0.03, 0.029, 0.077]
    position: [0.461, -0.075, 0.1385]
    yaw: -1.469
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj24
    shape: cylinder
    radius: 0.014
    height: 0.062
    position: [0.3355, -0.3275, 0.131]
    yaw: 2.615
    on: table
    mass: 0.095
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj25
    shape: box
    size: [0.028, 0.037, 0.102]
    position: [0.35, 0.2835, 0.151]
    yaw: 2.837
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
  - name: obj26
    shape: cylinder
    radius: 0.013
    height: 0.062
    position: [0.318, 0.32, 0.131]
    yaw: -2.884
    on: table
    mass: 0.17
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj27
    shape: cylinder
    radius: 0.017
    height: 0.112
    position: [0.3815, -0.282, 0.156]
    yaw: 2.21
    on: table
    mass: 0.095
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj28
    shape: box
    size: [0.04, 0.04, 0.079]
    position: [0.4835, 0.326, 0.1395]
    yaw: -2.558
    on: table
    mass: 0.19
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj29
    shape: cylinder
    radius: 0.013
    height: 0.113
    position: [0.3665, -0.173, 0.1565]
    yaw: -2.212
    on: table
    mass: 0.055
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj30
    shape: cylinder
    radius: 0.0195
    height: 0.102
    position: [0.4315, -0.273, 0.151]
    yaw: -1.344
    on: table
    mass: 0.17
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj31
    shape: box
    size: [0.034, 0.036, 0.101]
    position: [0.408, 0.336, 0.1505]
    yaw: -1.859
    on: table
    mass: 0.18
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj32
    shape: box
    size: [0.041, 0.029, 0.066]
    position: [0.4695, -0.3175, 0.133]
    yaw: -2.169
    on: table
    mass: 0.145
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj33
    shape: cylinder
    radius: 0.021
    height: 0.112
    position: [0.2585, 0.316, 0.156]
    yaw: 0.56
    on: table
    mass: 0.155
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj34
    shape: box
    size: [0.027, 0.032, 0.104]
    position: [0.4015, -0.3395, 0.152]
    yaw: 2.062
    on: table
    mass: 0.195
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj35
    shape: cylinder
    radius: 0.0175
    height: 0.082
    position: [0.292, 0.255, 0.141]
    yaw: -1.592
    on: table
    mass: 0.165
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
goal:
  - (holding ?arm red)
