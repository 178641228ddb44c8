name: clutter_35_s20_v3
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 20, variant 3."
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
    height: 0.104
    position: [0.406, 0.025, 0.152]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0165
    height: 0.093
    position: [0.4715, 0.055, 0.1465]
    yaw: 0.428
    on: table
    mass: 0.125
    color: [0.95, 0.8, 0.15, 1]
  - name: obj02
    shape: box
    size: [0.029, 0.026, 0.12]
    position: [0.4235, 0.094, 0.16]
    yaw: 1.326
    on: table
    mass: 0.15
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj03
    shape: cylinder
    radius: 0.0135
    height: 0.094
    position: [0.3645, 0.079, 0.147]
    yaw: 2.224
    on: table
    mass: 0.11
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj04
    shape: box
    size: [0.026, 0.03, 0.113]
    position: [0.3365, 0.0265, 0.1565]
    yaw: 3.121
    on: table
    mass: 0.145
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj05
    shape: box
    size: [0.03, 0.032, 0.116]
    position: [0.36, -0.0305, 0.158]
    yaw: -2.264185307
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj06
    shape: box
    size: [0.032, 0.034, 0.099]
    position: [0.421, -0.0485, 0.1495]
    yaw: -1.367185307
    on: table
    mass: 0.125
    color: [0.95, 0.8, 0.15, 1]
  - name: obj07
    shape: box
    size: [0.035, 0.032, 0.086]
    position: [0.476, -0.0105, 0.143]
    yaw: -0.4691853072
    on: table
    mass: 0.155
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj08
    shape: cylinder
    radius: 0.02
    height: 0.065
    position: [0.4235, 0.4345, 0.1325]
    yaw: 0.674
    on: table
    mass: 0.185
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj09
    shape: box
    size: [0.029, 0.04, 0.066]
    position: [0.472, -0.441, 0.133]
    yaw: 2.955
    on: table
    mass: 0.05
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj10
    shape: cylinder
    radius: 0.018
    height: 0.063
    position: [0.514, 0.4185, 0.1315]
    yaw: 0.024
    on: table
    mass: 0.155
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj11
    shape: box
    size: [0.037, 0.031, 0.066]
    position: [0.4225, -0.4385, 0.133]
    yaw: 1.561
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj12
    shape: cylinder
    radius: 0.017
    height: 0.079
    position: [0.4665, 0.457, 0.1395]
    yaw: 1.198
    on: table
    mass: 0.19
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj13
    shape: cylinder
    radius: 0.0155
    height: 0.069
    position: [0.524, -0.412, 0.1345]
    yaw: -0.798
    on: table
    mass: 0.105
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj14
    shape: cylinder
    radius: 0.021
    height: 0.088
    position: [0.452, -0.111, 0.144]
    yaw: -2.895
    on: table
    mass: 0.15
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj15
    shape: cylinder
    radius: 0.0155
    height: 0.066
    position: [0.5035, 0.107, 0.133]
    yaw: -0.333
    on: table
    mass: 0.145
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj16
    shape: cylinder
    radius: 0.0135
    height: 0.06
    position: [0.4495, 0.2605, 0.13]
    yaw: -2.117
    on: table
    mass: 0.14
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj17
    shape: box
    size: [0.029, 0.037, 0.079]
    position: [0.4735, -0.194, 0.1395]
    yaw: -1.24
    on: table
    mass: 0.165
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj18
    shape: box
    size: [0.034, 0.037, 0.07]
    position: [0.3385, -0.2255, 0.135]
    yaw: 0.588
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj19
    shape: cylinder
    radius: 0.016
    height: 0.112
    position: [0.4365, -0.2535, 0.156]
    yaw: -1.515
    on: table
    mass: 0.15
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj20
    shape: cylinder
    radius: 0.017
    height: 0.077
    position: [0.288, -0.2565, 0.1385]
    yaw: -2.631
    on: table
    mass: 0.145
    color: [0.55, 0.35, 0.75, 1]
  - name: obj21
    shape: box
    size: [0.025, 0.026, 0.073]
    position: [0.3995, 0.235, 0.1365]
    yaw: 2.012
    on: table
    mass: 0.08
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj22
    shape: cylinder
    radius: 0.017
    height: 0.1
    position: [0.3845, 0.3205, 0.15]
    yaw: 2.238
    on: table
    mass: 0.07
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj23
    shape: cylinder
    radius: 0.0125
    height: 0.097
    position: [0.3475, 0.298, 0.1485]
    yaw: 2.226
    on: table
    mass: 0.095
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj24
    shape: box
    size: [0.029, 0.031, 0.068]
    position: [0.454, 0.214, 0.134]
    yaw: 0.438
    on: table
    mass: 0.145
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj25
    shape: cylinder
    radius: 0.0175
    height: 0.107
    position: [0.248, 0.3085, 0.1535]
    yaw: 0.059
    on: table
    mass: 0.085
    color: [0.95, 0.8, 0.15, 1]
  - name: obj26
    shape: cylinder
    radius: 0.016
    height: 0.061
    position: [0.482, 0.164, 0.1305]
    yaw: -1.804
    on: table
    mass: 0.075
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj27
    shape: cylinder
    radius: 0.017
    height: 0.093
    position: [0.3065, 0.3405, 0.1465]
    yaw: 2.532
    on: table
    mass: 0.085
    color: [0.15, 0.65, 0.3, 1]
  - name: obj28
    shape: cylinder
    radius: 0.0155
    height: 0.1
    position: [0.3415, -0.278, 0.15]
    yaw: -1.357
    on: table
    mass: 0.1
    color: [0.2, 0.45, 0.85, 1]
  - name: obj29
    shape: box
    size: [0.033, 0.029, 0.097]
    position: [0.3885, -0.3165, 0.1485]
    yaw: -1.83
    on: table
    mass: 0.135
    color: [0.6, 0.6, 0.6, 1]
  - name: obj30
    shape: box
    size: [0.04, 0.034, 0.07]
    position: [0.455, -0.2975, 0.135]
    yaw: 0.732
    on: table
    mass: 0.1
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj31
    shape: cylinder
    radius: 0.021
    height: 0.112
    position: [0.4965, 0.2935, 0.156]
    yaw: -1.788
    on: table
    mass: 0.105
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj32
    shape: cylinder
    radius: 0.0175
    height: 0.095
    position: [0.5005, -0.1395, 0.1475]
    yaw: 0.786
    on: table
    mass: 0.19
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj33
    shape: cylinder
    radius: 0.0195
    height: 0.086
    position: [0.3035, -0.3275, 0.143]
    yaw: 2.044
    on: table
    mass: 0.08
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj34
    shape: cylinder
    radius: 0.0185
    height: 0.119
    position: [0.4375, 0.3105, 0.1595]
    yaw: -2.972
    on: table
    mass: 0.17
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj35
    shape: box
    size: [0.025, 0.04, 0.107]
    position: [0.408, -0.144, 0.1535]
    yaw: -1.689
    on: table
    mass: 0.115
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
goal:
  - (holding ?arm red)
