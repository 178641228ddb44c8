name: clutter_30_s8_v5
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 8, variant 5."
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
    radius: 0.018
    height: 0.103
    position: [0.386, 0.002, 0.1515]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.028, 0.034, 0.087]
    position: [0.456, 0.0245, 0.1435]
    yaw: 0.311
    on: table
    mass: 0.18
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj02
    shape: box
    size: [0.033, 0.027, 0.098]
    position: [0.414, 0.076, 0.149]
    yaw: 1.209
    on: table
    mass: 0.15
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj03
    shape: cylinder
    radius: 0.017
    height: 0.115
    position: [0.346, 0.069, 0.1575]
    yaw: 2.106
    on: table
    mass: 0.1
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj04
    shape: cylinder
    radius: 0.0155
    height: 0.088
    position: [0.312, 0.0125, 0.144]
    yaw: 3.004
    on: table
    mass: 0.195
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj05
    shape: box
    size: [0.027, 0.032, 0.091]
    position: [0.333, -0.0485, 0.1455]
    yaw: -2.381185307
    on: table
    mass: 0.175
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj06
    shape: cylinder
    radius: 0.018
    height: 0.105
    position: [0.3925, -0.0745, 0.1525]
    yaw: -1.484185307
    on: table
    mass: 0.19
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj07
    shape: box
    size: [0.03, 0.034, 0.109]
    position: [0.4475, -0.039, 0.1545]
    yaw: -0.5861853072
    on: table
    mass: 0.16
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj08
    shape: box
    size: [0.029, 0.04, 0.066]
    position: [0.421, 0.4345, 0.133]
    yaw: 2.791
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj09
    shape: cylinder
    radius: 0.0145
    height: 0.06
    position: [0.427, -0.41, 0.13]
    yaw: -0.392
    on: table
    mass: 0.135
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj10
    shape: box
    size: [0.025, 0.027, 0.078]
    position: [0.5015, 0.417, 0.139]
    yaw: -0.481
    on: table
    mass: 0.15
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj11
    shape: box
    size: [0.035, 0.036, 0.079]
    position: [0.4815, -0.446, 0.1395]
    yaw: 0.978
    on: table
    mass: 0.1
    color: [0.6, 0.6, 0.6, 1]
  - name: obj12
    shape: box
    size: [0.036, 0.03, 0.077]
    position: [0.468, 0.441, 0.1385]
    yaw: -1.915
    on: table
    mass: 0.185
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj13
    shape: cylinder
    radius: 0.0185
    height: 0.077
    position: [0.419, -0.455, 0.1385]
    yaw: -1.146
    on: table
    mass: 0.145
    color: [0.2, 0.7, 0.75, 1]
  - name: obj14
    shape: cylinder
    radius: 0.013
    height: 0.097
    position: [0.4175, 0.277, 0.1485]
    yaw: -1.09
    on: table
    mass: 0.165
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj15
    shape: box
    size: [0.032, 0.027, 0.076]
    position: [0.3365, -0.2325, 0.138]
    yaw: 0.601
    on: table
    mass: 0.155
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj16
    shape: cylinder
    radius: 0.0205
    height: 0.064
    position: [0.4145, -0.15, 0.132]
    yaw: 0.956
    on: table
    mass: 0.095
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj17
    shape: cylinder
    radius: 0.02
    height: 0.073
    position: [0.4235, 0.219, 0.1365]
    yaw: -0.623
    on: table
    mass: 0.175
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj18
    shape: cylinder
    radius: 0.0165
    height: 0.092
    position: [0.296, -0.249, 0.146]
    yaw: -2.195
    on: table
    mass: 0.085
    color: [0.9, 0.55, 0.2, 1]
  - name: obj19
    shape: box
    size: [0.041, 0.029, 0.119]
    position: [0.3705, -0.276, 0.1595]
    yaw: 1.15
    on: table
    mass: 0.07
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj20
    shape: box
    size: [0.035, 0.026, 0.079]
    position: [0.495, 0.261, 0.1395]
    yaw: 0.884
    on: table
    mass: 0.08
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj21
    shape: box
    size: [0.038, 0.028, 0.107]
    position: [0.447, -0.306, 0.1535]
    yaw: -1.121
    on: table
    mass: 0.185
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj22
    shape: cylinder
    radius: 0.0145
    height: 0.115
    position: [0.3935, -0.3295, 0.1575]
    yaw: -1.135
    on: table
    mass: 0.075
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj23
    shape: cylinder
    radius: 0.016
    height: 0.071
    position: [0.4985, 0.323, 0.1355]
    yaw: -1.341
    on: table
    mass: 0.095
    color: [0.6, 0.6, 0.6, 1]
  - name: obj24
    shape: box
    size: [0.034, 0.032, 0.112]
    position: [0.478, 0.1625, 0.156]
    yaw: 1.981
    on: table
    mass: 0.175
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj25
    shape: cylinder
    radius: 0.016
    height: 0.12
    position: [0.501, -0.067, 0.16]
    yaw: 2.613
    on: table
    mass: 0.065
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj26
    shape: box
    size: [0.037, 0.027, 0.115]
    position: [0.46, -0.199, 0.1575]
    yaw: -2.28
    on: table
    mass: 0.13
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj27
    shape: box
    size: [0.027, 0.033, 0.064]
    position: [0.492, -0.255, 0.132]
    yaw: 1.862
    on: table
    mass: 0.075
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj28
    shape: cylinder
    radius: 0.015
    height: 0.117
    position: [0.375, 0.205, 0.1585]
    yaw: -1.493
    on: table
    mass: 0.095
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj29
    shape: cylinder
    radius: 0.014
    height: 0.095
    position: [0.4335, -0.2525, 0.1475]
    yaw: -1.976
    on: table
    mass: 0.095
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj30
    shape: box
    size: [0.032, 0.035, 0.102]
    position: [0.417, 0.3275, 0.151]
    yaw: 1.439
    on: table
    mass: 0.17
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
goal:
  - (holding ?arm red)
