name: clutter_35_s12_v10
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 12, variant 10."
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
    height: 0.106
    position: [0.395, -0.03, 0.153]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.031, 0.029, 0.1]
    position: [0.4625, -0.0115, 0.15]
    yaw: 0.269
    on: table
    mass: 0.105
    color: [0.15, 0.65, 0.3, 1]
  - name: obj02
    shape: box
    size: [0.034, 0.035, 0.098]
    position: [0.424, 0.0375, 0.149]
    yaw: 1.167
    on: table
    mass: 0.125
    color: [0.6, 0.6, 0.6, 1]
  - name: obj03
    shape: box
    size: [0.033, 0.027, 0.097]
    position: [0.3615, 0.032, 0.1485]
    yaw: 2.064
    on: table
    mass: 0.1
    color: [0.6, 0.6, 0.6, 1]
  - name: obj04
    shape: cylinder
    radius: 0.0165
    height: 0.108
    position: [0.3235, -0.017, 0.154]
    yaw: 2.962
    on: table
    mass: 0.13
    color: [0.15, 0.65, 0.3, 1]
  - name: obj05
    shape: cylinder
    radius: 0.0145
    height: 0.109
    position: [0.342, -0.076, 0.1545]
    yaw: -2.424185307
    on: table
    mass: 0.145
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj06
    shape: cylinder
    radius: 0.0155
    height: 0.104
    position: [0.398, -0.1015, 0.152]
    yaw: -1.526185307
    on: table
    mass: 0.155
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj07
    shape: cylinder
    radius: 0.0145
    height: 0.105
    position: [0.4525, -0.072, 0.1525]
    yaw: -0.6281853072
    on: table
    mass: 0.12
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj08
    shape: box
    size: [0.032, 0.03, 0.073]
    position: [0.495, 0.4255, 0.1365]
    yaw: -0.316
    on: table
    mass: 0.15
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj09
    shape: cylinder
    radius: 0.0175
    height: 0.066
    position: [0.4725, -0.4185, 0.133]
    yaw: -0.599
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj10
    shape: box
    size: [0.033, 0.035, 0.072]
    position: [0.441, 0.4375, 0.136]
    yaw: -1.789
    on: table
    mass: 0.165
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj11
    shape: box
    size: [0.042, 0.04, 0.062]
    position: [0.5165, -0.4465, 0.131]
    yaw: -1.749
    on: table
    mass: 0.2
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj12
    shape: cylinder
    radius: 0.014
    height: 0.066
    position: [0.5245, 0.458, 0.133]
    yaw: -0.837
    on: table
    mass: 0.18
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj13
    shape: cylinder
    radius: 0.019
    height: 0.076
    position: [0.435, -0.4485, 0.138]
    yaw: -0.373
    on: table
    mass: 0.12
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj14
    shape: cylinder
    radius: 0.019
    height: 0.102
    position: [0.353, 0.2025, 0.151]
    yaw: -1.321
    on: table
    mass: 0.08
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj15
    shape: cylinder
    radius: 0.0205
    height: 0.068
    position: [0.3865, 0.273, 0.134]
    yaw: 0.989
    on: table
    mass: 0.185
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj16
    shape: cylinder
    radius: 0.0185
    height: 0.068
    position: [0.2855, -0.2695, 0.134]
    yaw: -2.271
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj17
    shape: box
    size: [0.038, 0.027, 0.074]
    position: [0.439, -0.294, 0.137]
    yaw: -0.62
    on: table
    mass: 0.145
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj18
    shape: cylinder
    radius: 0.018
    height: 0.115
    position: [0.4775, -0.2345, 0.1575]
    yaw: 2.948
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj19
    shape: cylinder
    radius: 0.0125
    height: 0.105
    position: [0.4435, -0.2115, 0.1525]
    yaw: -0.346
    on: table
    mass: 0.08
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj20
    shape: box
    size: [0.027, 0.035, 0.115]
    position: [0.395, -0.201, 0.1575]
    yaw: 2.36
    on: table
    mass: 0.1
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj21
    shape: cylinder
    radius: 0.0155
    height: 0.103
    position: [0.456, 0.2815, 0.1515]
    yaw: -1.114
    on: table
    mass: 0.1
    color: [0.45, 0.3, 0.2, 1]
  - name: obj22
    shape: cylinder
    radius: 0.019
    height: 0.113
    position: [0.3745, -0.293, 0.1565]
    yaw: -1.93
    on: table
    mass: 0.2
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj23
    shape: cylinder
    radius: 0.0205
    height: 0.084
    position: [0.4445, 0.1345, 0.142]
    yaw: 2.83
    on: table
    mass: 0.08
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj24
    shape: box
    size: [0.035, 0.029, 0.114]
    position: [0.441, -0.119, 0.157]
    yaw: 1.028
    on: table
    mass: 0.14
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj25
    shape: cylinder
    radius: 0.018
    height: 0.109
    position: [0.493, 0.117, 0.1545]
    yaw: -1.621
    on: table
    mass: 0.095
    color: [0.55, 0.35, 0.75, 1]
  - name: obj26
    shape: box
    size: [0.029, 0.036, 0.092]
    position: [0.4055, 0.178, 0.146]
    yaw: -2.249
    on: table
    mass: 0.155
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj27
    shape: box
    size: [0.028, 0.038, 0.109]
    position: [0.484, 0.0475, 0.1545]
    yaw: 0.7
    on: table
    mass: 0.105
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj28
    shape: cylinder
    radius: 0.0155
    height: 0.107
    position: [0.323, -0.3255, 0.1535]
    yaw: 1.496
    on: table
    mass: 0.11
    color: [0.9, 0.55, 0.2, 1]
  - name: obj29
    shape: box
    size: [0.037, 0.039, 0.098]
    position: [0.3355, -0.2115, 0.149]
    yaw: -0.189
    on: table
    mass: 0.135
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj30
    shape: box
    size: [0.037, 0.03, 0.099]
    position: [0.4865, 0.18, 0.1495]
    yaw: -0.594
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
  - name: obj31
    shape: cylinder
    radius: 0.0205
    height: 0.101
    position: [0.468, -0.1655, 0.1505]
    yaw: 0.402
    on: table
    mass: 0.05
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj32
    shape: box
    size: [0.037, 0.038, 0.076]
    position: [0.3225, 0.3185, 0.138]
    yaw: 2.783
    on: table
    mass: 0.105
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj33
    shape: cylinder
    radius: 0.02
    height: 0.069
    position: [0.478, 0.3215, 0.1345]
    yaw: 1.203
    on: table
    mass: 0.07
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj34
    shape: cylinder
    radius: 0.0155
    height: 0.086
    position: [0.3645, -0.165, 0.143]
    yaw: 2.517
    on: table
    mass: 0.055
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj35
    shape: cylinder
    radius: 0.014
    height: 0.112
    position: [0.2565, -0.344, 0.156]
    yaw: 1.832
    on: table
    mass: 0.195
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
