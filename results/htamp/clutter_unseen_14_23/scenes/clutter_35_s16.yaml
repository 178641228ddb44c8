name: clutter_35_s16_v6
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 16, variant 6."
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
    height: 0.097
    position: [0.386, -0.017, 0.1485]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.036, 0.031, 0.091]
    position: [0.4525, 0.008, 0.1455]
    yaw: 0.358
    on: table
    mass: 0.13
    color: [0.2, 0.7, 0.75, 1]
  - name: obj02
    shape: box
    size: [0.031, 0.027, 0.089]
    position: [0.407, 0.048, 0.1445]
    yaw: 1.256
    on: table
    mass: 0.16
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj03
    shape: cylinder
    radius: 0.0135
    height: 0.102
    position: [0.349, 0.0395, 0.151]
    yaw: 2.153
    on: table
    mass: 0.15
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj04
    shape: cylinder
    radius: 0.0135
    height: 0.103
    position: [0.3175, -0.0105, 0.1515]
    yaw: 3.051
    on: table
    mass: 0.2
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj05
    shape: box
    size: [0.033, 0.03, 0.086]
    position: [0.3355, -0.07, 0.143]
    yaw: -2.334185307
    on: table
    mass: 0.12
    color: [0.95, 0.8, 0.15, 1]
  - name: obj06
    shape: cylinder
    radius: 0.0125
    height: 0.109
    position: [0.395, -0.0835, 0.1545]
    yaw: -1.437185307
    on: table
    mass: 0.195
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj07
    shape: cylinder
    radius: 0.014
    height: 0.098
    position: [0.448, -0.054, 0.149]
    yaw: -0.5391853072
    on: table
    mass: 0.105
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj08
    shape: box
    size: [0.035, 0.041, 0.065]
    position: [0.4795, 0.425, 0.1325]
    yaw: -1.404
    on: table
    mass: 0.175
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj09
    shape: cylinder
    radius: 0.0185
    height: 0.072
    position: [0.4445, -0.4455, 0.136]
    yaw: 2.443
    on: table
    mass: 0.135
    color: [0.9, 0.55, 0.2, 1]
  - name: obj10
    shape: cylinder
    radius: 0.016
    height: 0.061
    position: [0.523, 0.455, 0.1305]
    yaw: -1.231
    on: table
    mass: 0.06
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj11
    shape: cylinder
    radius: 0.013
    height: 0.074
    position: [0.494, -0.458, 0.137]
    yaw: 3.013
    on: table
    mass: 0.15
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj12
    shape: box
    size: [0.026, 0.036, 0.069]
    position: [0.4275, 0.446, 0.1345]
    yaw: 2.839
    on: table
    mass: 0.085
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj13
    shape: box
    size: [0.026, 0.036, 0.062]
    position: [0.513, -0.418, 0.131]
    yaw: -0.442
    on: table
    mass: 0.195
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj14
    shape: box
    size: [0.04, 0.031, 0.081]
    position: [0.354, 0.201, 0.1405]
    yaw: -1.432
    on: table
    mass: 0.18
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj15
    shape: cylinder
    radius: 0.0175
    height: 0.066
    position: [0.453, 0.3035, 0.133]
    yaw: -1.266
    on: table
    mass: 0.055
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj16
    shape: cylinder
    radius: 0.0195
    height: 0.097
    position: [0.3115, -0.219, 0.1485]
    yaw: 2.932
    on: table
    mass: 0.165
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj17
    shape: box
    size: [0.036, 0.041, 0.117]
    position: [0.3685, -0.2685, 0.1585]
    yaw: -2.109
    on: table
    mass: 0.19
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj18
    shape: cylinder
    radius: 0.014
    height: 0.087
    position: [0.411, -0.1615, 0.1435]
    yaw: -1.562
    on: table
    mass: 0.175
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj19
    shape: box
    size: [0.039, 0.028, 0.078]
    position: [0.3285, 0.274, 0.139]
    yaw: 2.788
    on: table
    mass: 0.17
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj20
    shape: box
    size: [0.037, 0.029, 0.061]
    position: [0.394, 0.167, 0.1305]
    yaw: -1.934
    on: table
    mass: 0.06
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj21
    shape: cylinder
    radius: 0.013
    height: 0.081
    position: [0.273, -0.298, 0.1405]
    yaw: 2.738
    on: table
    mass: 0.135
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj22
    shape: cylinder
    radius: 0.0135
    height: 0.07
    position: [0.439, 0.108, 0.135]
    yaw: 1.32
    on: table
    mass: 0.055
    color: [0.9, 0.55, 0.2, 1]
    features: [small, light]
  - name: obj23
    shape: box
    size: [0.029, 0.029, 0.067]
    position: [0.3815, 0.288, 0.1335]
    yaw: 1.552
    on: table
    mass: 0.08
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj24
    shape: box
    size: [0.031, 0.033, 0.116]
    position: [0.4745, -0.1525, 0.158]
    yaw: -1.718
    on: table
    mass: 0.065
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj25
    shape: cylinder
    radius: 0.0175
    height: 0.099
    position: [0.4685, 0.143, 0.1495]
    yaw: -1.323
    on: table
    mass: 0.115
    color: [0.2, 0.7, 0.75, 1]
  - name: obj26
    shape: cylinder
    radius: 0.0175
    height: 0.095
    position: [0.3895, 0.2405, 0.1475]
    yaw: -2.388
    on: table
    mass: 0.085
    color: [0.45, 0.3, 0.2, 1]
  - name: obj27
    shape: box
    size: [0.04, 0.034, 0.105]
    position: [0.4405, 0.2525, 0.1525]
    yaw: 1.283
    on: table
    mass: 0.165
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj28
    shape: box
    size: [0.04, 0.034, 0.065]
    position: [0.401, -0.2195, 0.1325]
    yaw: 1.774
    on: table
    mass: 0.11
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj29
    shape: box
    size: [0.04, 0.037, 0.115]
    position: [0.266, 0.271, 0.1575]
    yaw: 2.896
    on: table
    mass: 0.115
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj30
    shape: cylinder
    radius: 0.0205
    height: 0.06
    position: [0.4735, -0.2765, 0.13]
    yaw: 0.329
    on: table
    mass: 0.12
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj31
    shape: cylinder
    radius: 0.014
    height: 0.061
    position: [0.4505, -0.339, 0.1305]
    yaw: -2.786
    on: table
    mass: 0.085
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj32
    shape: cylinder
    radius: 0.02
    height: 0.114
    position: [0.415, -0.295, 0.157]
    yaw: -0.625
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj33
    shape: box
    size: [0.04, 0.025, 0.076]
    position: [0.47, 0.074, 0.138]
    yaw: 0.217
    on: table
    mass: 0.12
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj34
    shape: box
    size: [0.031, 0.037, 0.062]
    position: [0.3515, -0.167, 0.131]
    yaw: -1.409
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj35
    shape: cylinder
    radius: 0.0205
    height: 0.116
    position: [0.473, -0.0915, 0.158]
    yaw: 2.393
    on: table
    mass: 0.2
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
