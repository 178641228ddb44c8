name: clutter_35_s3_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 3, variant 1."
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
    radius: 0.021
    height: 0.101
    position: [0.382, 0.021, 0.1505]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0175
    height: 0.092
    position: [0.4525, 0.0425, 0.146]
    yaw: 0.298
    on: table
    mass: 0.06
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj02
    shape: box
    size: [0.035, 0.032, 0.118]
    position: [0.4085, 0.0885, 0.159]
    yaw: 1.196
    on: table
    mass: 0.095
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj03
    shape: box
    size: [0.027, 0.035, 0.111]
    position: [0.3455, 0.0845, 0.1555]
    yaw: 2.093
    on: table
    mass: 0.145
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj04
    shape: cylinder
    radius: 0.0155
    height: 0.111
    position: [0.3095, 0.032, 0.1555]
    yaw: 2.991
    on: table
    mass: 0.08
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj05
    shape: box
    size: [0.028, 0.031, 0.106]
    position: [0.3325, -0.0245, 0.153]
    yaw: -2.394185307
    on: table
    mass: 0.13
    color: [0.9, 0.55, 0.2, 1]
  - name: obj06
    shape: box
    size: [0.026, 0.031, 0.107]
    position: [0.387, -0.0475, 0.1535]
    yaw: -1.497185307
    on: table
    mass: 0.06
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj07
    shape: box
    size: [0.034, 0.028, 0.113]
    position: [0.44, -0.0185, 0.1565]
    yaw: -0.5991853072
    on: table
    mass: 0.065
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj08
    shape: box
    size: [0.038, 0.035, 0.079]
    position: [0.5135, 0.4235, 0.1395]
    yaw: 1.408
    on: table
    mass: 0.07
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj09
    shape: box
    size: [0.035, 0.036, 0.071]
    position: [0.487, -0.4505, 0.1355]
    yaw: 1.043
    on: table
    mass: 0.125
    color: [0.95, 0.8, 0.15, 1]
  - name: obj10
    shape: cylinder
    radius: 0.0185
    height: 0.064
    position: [0.4515, 0.4475, 0.132]
    yaw: 2.521
    on: table
    mass: 0.2
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj11
    shape: cylinder
    radius: 0.0175
    height: 0.06
    position: [0.4335, -0.439, 0.13]
    yaw: 1.04
    on: table
    mass: 0.1
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj12
    shape: cylinder
    radius: 0.0145
    height: 0.073
    position: [0.4245, 0.4125, 0.1365]
    yaw: -0.07
    on: table
    mass: 0.05
    color: [0.9, 0.55, 0.2, 1]
    features: [small, light]
  - name: obj13
    shape: cylinder
    radius: 0.0175
    height: 0.073
    position: [0.52, -0.4135, 0.1365]
    yaw: -1.362
    on: table
    mass: 0.075
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj14
    shape: cylinder
    radius: 0.0145
    height: 0.08
    position: [0.4445, 0.177, 0.14]
    yaw: 2.457
    on: table
    mass: 0.11
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj15
    shape: cylinder
    radius: 0.0175
    height: 0.111
    position: [0.255, -0.308, 0.1555]
    yaw: 0.236
    on: table
    mass: 0.14
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj16
    shape: cylinder
    radius: 0.017
    height: 0.116
    position: [0.3315, -0.124, 0.158]
    yaw: -0.086
    on: table
    mass: 0.085
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj17
    shape: box
    size: [0.034, 0.035, 0.078]
    position: [0.344, -0.269, 0.139]
    yaw: -0.96
    on: table
    mass: 0.145
    color: [0.9, 0.55, 0.2, 1]
  - name: obj18
    shape: cylinder
    radius: 0.0165
    height: 0.097
    position: [0.444, -0.3215, 0.1485]
    yaw: -2.649
    on: table
    mass: 0.185
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj19
    shape: box
    size: [0.027, 0.032, 0.114]
    position: [0.48, 0.2355, 0.157]
    yaw: -0.246
    on: table
    mass: 0.1
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj20
    shape: box
    size: [0.038, 0.039, 0.071]
    position: [0.463, -0.221, 0.1355]
    yaw: -1.225
    on: table
    mass: 0.08
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj21
    shape: box
    size: [0.033, 0.032, 0.082]
    position: [0.3785, -0.222, 0.141]
    yaw: -1.043
    on: table
    mass: 0.18
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj22
    shape: box
    size: [0.036, 0.029, 0.062]
    position: [0.4145, 0.3355, 0.131]
    yaw: -1.896
    on: table
    mass: 0.185
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj23
    shape: cylinder
    radius: 0.0175
    height: 0.074
    position: [0.2825, -0.2565, 0.137]
    yaw: 2.98
    on: table
    mass: 0.12
    color: [0.45, 0.3, 0.2, 1]
  - name: obj24
    shape: box
    size: [0.037, 0.027, 0.082]
    position: [0.483, 0.1415, 0.141]
    yaw: -0.694
    on: table
    mass: 0.08
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj25
    shape: cylinder
    radius: 0.0205
    height: 0.105
    position: [0.3305, 0.3335, 0.1525]
    yaw: -2.687
    on: table
    mass: 0.055
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj26
    shape: cylinder
    radius: 0.0145
    height: 0.076
    position: [0.479, 0.2985, 0.138]
    yaw: -1.523
    on: table
    mass: 0.135
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj27
    shape: cylinder
    radius: 0.0135
    height: 0.095
    position: [0.458, -0.0955, 0.1475]
    yaw: -2.031
    on: table
    mass: 0.15
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj28
    shape: box
    size: [0.026, 0.027, 0.092]
    position: [0.3105, -0.2125, 0.146]
    yaw: 2.245
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj29
    shape: cylinder
    radius: 0.018
    height: 0.11
    position: [0.473, -0.05, 0.155]
    yaw: 0.379
    on: table
    mass: 0.195
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj30
    shape: box
    size: [0.033, 0.026, 0.075]
    position: [0.4115, -0.0995, 0.1375]
    yaw: 0.368
    on: table
    mass: 0.08
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj31
    shape: cylinder
    radius: 0.0195
    height: 0.109
    position: [0.294, -0.3375, 0.1545]
    yaw: -1.659
    on: table
    mass: 0.115
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj32
    shape: cylinder
    radius: 0.0135
    height: 0.06
    position: [0.41, 0.274, 0.13]
    yaw: 2.938
    on: table
    mass: 0.165
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj33
    shape: cylinder
    radius: 0.0205
    height: 0.078
    position: [0.3805, 0.204, 0.139]
    yaw: 2.975
    on: table
    mass: 0.075
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj34
    shape: cylinder
    radius: 0.0145
    height: 0.079
    position: [0.479, -0.1365, 0.1395]
    yaw: -1.812
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj35
    shape: box
    size: [0.037, 0.034, 0.085]
    position: [0.4045, -0.168, 0.1425]
    yaw: 1.217
    on: table
    mass: 0.19
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
goal:
  - (holding ?arm red)
