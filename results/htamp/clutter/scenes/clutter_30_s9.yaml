name: clutter_30_s9_v15
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 9, variant 15."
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
    height: 0.102
    position: [0.398, -0.027, 0.151]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.016
    height: 0.091
    position: [0.463, 0.0195, 0.1455]
    yaw: 0.622
    on: table
    mass: 0.12
    color: [0.15, 0.65, 0.3, 1]
  - name: obj02
    shape: cylinder
    radius: 0.0125
    height: 0.11
    position: [0.4015, 0.0445, 0.155]
    yaw: 1.52
    on: table
    mass: 0.075
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj03
    shape: box
    size: [0.029, 0.029, 0.111]
    position: [0.339, 0.025, 0.1555]
    yaw: 2.418
    on: table
    mass: 0.18
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj04
    shape: cylinder
    radius: 0.0145
    height: 0.093
    position: [0.3225, -0.0405, 0.1465]
    yaw: -2.968185307
    on: table
    mass: 0.16
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj05
    shape: box
    size: [0.033, 0.033, 0.088]
    position: [0.3595, -0.0975, 0.144]
    yaw: -2.070185307
    on: table
    mass: 0.195
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj06
    shape: box
    size: [0.025, 0.035, 0.107]
    position: [0.4265, -0.095, 0.1535]
    yaw: -1.173185307
    on: table
    mass: 0.115
    color: [0.2, 0.45, 0.85, 1]
  - name: obj07
    shape: box
    size: [0.036, 0.035, 0.106]
    position: [0.472, -0.048, 0.153]
    yaw: -0.2751853072
    on: table
    mass: 0.175
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj08
    shape: box
    size: [0.025, 0.037, 0.074]
    position: [0.427, 0.432, 0.137]
    yaw: 0.613
    on: table
    mass: 0.06
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj09
    shape: cylinder
    radius: 0.014
    height: 0.067
    position: [0.474, -0.413, 0.1335]
    yaw: -3.131
    on: table
    mass: 0.095
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj10
    shape: box
    size: [0.027, 0.031, 0.071]
    position: [0.5175, 0.451, 0.1355]
    yaw: 2.4
    on: table
    mass: 0.11
    color: [0.45, 0.3, 0.2, 1]
  - name: obj11
    shape: cylinder
    radius: 0.017
    height: 0.076
    position: [0.5215, -0.4275, 0.138]
    yaw: -0.571
    on: table
    mass: 0.085
    color: [0.15, 0.65, 0.3, 1]
  - name: obj12
    shape: box
    size: [0.039, 0.029, 0.068]
    position: [0.4755, 0.4305, 0.134]
    yaw: 2.213
    on: table
    mass: 0.175
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj13
    shape: cylinder
    radius: 0.0195
    height: 0.064
    position: [0.445, -0.449, 0.132]
    yaw: 2.553
    on: table
    mass: 0.2
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj14
    shape: cylinder
    radius: 0.0145
    height: 0.114
    position: [0.456, 0.218, 0.157]
    yaw: 1.376
    on: table
    mass: 0.155
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj15
    shape: box
    size: [0.034, 0.042, 0.062]
    position: [0.4895, -0.1695, 0.131]
    yaw: 2.828
    on: table
    mass: 0.05
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj16
    shape: cylinder
    radius: 0.016
    height: 0.097
    position: [0.2845, 0.326, 0.1485]
    yaw: -0.331
    on: table
    mass: 0.055
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj17
    shape: cylinder
    radius: 0.017
    height: 0.091
    position: [0.4525, -0.3225, 0.1455]
    yaw: 0.996
    on: table
    mass: 0.19
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj18
    shape: cylinder
    radius: 0.0145
    height: 0.086
    position: [0.412, 0.2625, 0.143]
    yaw: 0.23
    on: table
    mass: 0.145
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj19
    shape: cylinder
    radius: 0.0155
    height: 0.117
    position: [0.4585, 0.3165, 0.1585]
    yaw: 2.861
    on: table
    mass: 0.12
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj20
    shape: box
    size: [0.037, 0.035, 0.074]
    position: [0.3435, 0.127, 0.137]
    yaw: 0.413
    on: table
    mass: 0.18
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj21
    shape: box
    size: [0.033, 0.034, 0.08]
    position: [0.3295, -0.324, 0.14]
    yaw: 1.486
    on: table
    mass: 0.14
    color: [0.2, 0.45, 0.85, 1]
  - name: obj22
    shape: box
    size: [0.039, 0.028, 0.11]
    position: [0.2945, 0.2755, 0.155]
    yaw: -1.476
    on: table
    mass: 0.075
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj23
    shape: box
    size: [0.042, 0.034, 0.065]
    position: [0.405, 0.1045, 0.1325]
    yaw: 2.42
    on: table
    mass: 0.1
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj24
    shape: box
    size: [0.037, 0.039, 0.068]
    position: [0.397, -0.3155, 0.134]
    yaw: -2.219
    on: table
    mass: 0.085
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj25
    shape: cylinder
    radius: 0.016
    height: 0.091
    position: [0.3625, 0.2625, 0.1455]
    yaw: 0.82
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj26
    shape: cylinder
    radius: 0.016
    height: 0.065
    position: [0.472, 0.1715, 0.1325]
    yaw: 0.889
    on: table
    mass: 0.095
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj27
    shape: cylinder
    radius: 0.02
    height: 0.105
    position: [0.4155, -0.19, 0.1525]
    yaw: -1.233
    on: table
    mass: 0.085
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj28
    shape: cylinder
    radius: 0.016
    height: 0.061
    position: [0.3045, 0.226, 0.1305]
    yaw: -1.302
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj29
    shape: cylinder
    radius: 0.021
    height: 0.09
    position: [0.3615, 0.1845, 0.145]
    yaw: 1.803
    on: table
    mass: 0.07
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj30
    shape: box
    size: [0.031, 0.027, 0.097]
    position: [0.4795, -0.2715, 0.1485]
    yaw: 1.804
    on: table
    mass: 0.195
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
goal:
  - (holding ?arm red)
