name: clutter_35_s9_v3
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 9, variant 3."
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
    height: 0.104
    position: [0.395, -0.019, 0.152]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.016
    height: 0.112
    position: [0.4615, 0.013, 0.156]
    yaw: 0.451
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj02
    shape: box
    size: [0.03, 0.026, 0.107]
    position: [0.411, 0.051, 0.1535]
    yaw: 1.348
    on: table
    mass: 0.14
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj03
    shape: cylinder
    radius: 0.0145
    height: 0.089
    position: [0.35, 0.037, 0.1445]
    yaw: 2.246
    on: table
    mass: 0.08
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj04
    shape: box
    size: [0.025, 0.036, 0.107]
    position: [0.3235, -0.019, 0.1535]
    yaw: -3.139185307
    on: table
    mass: 0.2
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj05
    shape: cylinder
    radius: 0.014
    height: 0.105
    position: [0.349, -0.077, 0.1525]
    yaw: -2.242185307
    on: table
    mass: 0.085
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj06
    shape: box
    size: [0.026, 0.031, 0.12]
    position: [0.411, -0.0875, 0.16]
    yaw: -1.344185307
    on: table
    mass: 0.145
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj07
    shape: box
    size: [0.028, 0.034, 0.098]
    position: [0.4565, -0.0485, 0.149]
    yaw: -0.4471853072
    on: table
    mass: 0.135
    color: [0.15, 0.65, 0.3, 1]
  - name: obj08
    shape: cylinder
    radius: 0.0185
    height: 0.062
    position: [0.436, 0.4515, 0.131]
    yaw: 0.132
    on: table
    mass: 0.175
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj09
    shape: box
    size: [0.03, 0.037, 0.075]
    position: [0.4985, -0.452, 0.1375]
    yaw: 1.427
    on: table
    mass: 0.12
    color: [0.45, 0.3, 0.2, 1]
  - name: obj10
    shape: cylinder
    radius: 0.018
    height: 0.073
    position: [0.4745, 0.419, 0.1365]
    yaw: -0.319
    on: table
    mass: 0.085
    color: [0.95, 0.8, 0.15, 1]
  - name: obj11
    shape: box
    size: [0.029, 0.032, 0.064]
    position: [0.4355, -0.453, 0.132]
    yaw: -2.564
    on: table
    mass: 0.06
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj12
    shape: cylinder
    radius: 0.02
    height: 0.077
    position: [0.517, 0.454, 0.1385]
    yaw: 2.227
    on: table
    mass: 0.185
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj13
    shape: box
    size: [0.029, 0.032, 0.071]
    position: [0.522, -0.4125, 0.1355]
    yaw: -1.672
    on: table
    mass: 0.105
    color: [0.6, 0.6, 0.6, 1]
  - name: obj14
    shape: cylinder
    radius: 0.016
    height: 0.06
    position: [0.451, -0.258, 0.13]
    yaw: 1.711
    on: table
    mass: 0.195
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj15
    shape: cylinder
    radius: 0.013
    height: 0.08
    position: [0.237, 0.3375, 0.14]
    yaw: -2.766
    on: table
    mass: 0.125
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj16
    shape: cylinder
    radius: 0.0165
    height: 0.09
    position: [0.34, -0.237, 0.145]
    yaw: -2.597
    on: table
    mass: 0.14
    color: [0.45, 0.3, 0.2, 1]
  - name: obj17
    shape: cylinder
    radius: 0.0165
    height: 0.089
    position: [0.493, 0.335, 0.1445]
    yaw: -1.946
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
  - name: obj18
    shape: cylinder
    radius: 0.0155
    height: 0.095
    position: [0.3285, 0.287, 0.1475]
    yaw: -2.644
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj19
    shape: cylinder
    radius: 0.016
    height: 0.119
    position: [0.493, 0.104, 0.1595]
    yaw: -2.853
    on: table
    mass: 0.055
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj20
    shape: box
    size: [0.036, 0.034, 0.096]
    position: [0.303, 0.239, 0.148]
    yaw: -1.742
    on: table
    mass: 0.13
    color: [0.15, 0.65, 0.3, 1]
  - name: obj21
    shape: cylinder
    radius: 0.0135
    height: 0.091
    position: [0.432, 0.1485, 0.1455]
    yaw: 0.253
    on: table
    mass: 0.19
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj22
    shape: box
    size: [0.033, 0.03, 0.09]
    position: [0.483, -0.1265, 0.145]
    yaw: -0.767
    on: table
    mass: 0.075
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj23
    shape: box
    size: [0.038, 0.027, 0.1]
    position: [0.39, 0.206, 0.15]
    yaw: 0.793
    on: table
    mass: 0.12
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj24
    shape: cylinder
    radius: 0.0155
    height: 0.075
    position: [0.4295, -0.155, 0.1375]
    yaw: 2.439
    on: table
    mass: 0.095
    color: [0.2, 0.45, 0.85, 1]
  - name: obj25
    shape: box
    size: [0.037, 0.027, 0.091]
    position: [0.4785, -0.2095, 0.1455]
    yaw: 2.324
    on: table
    mass: 0.195
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj26
    shape: cylinder
    radius: 0.0165
    height: 0.114
    position: [0.4215, 0.334, 0.157]
    yaw: 0.144
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj27
    shape: box
    size: [0.038, 0.027, 0.099]
    position: [0.2475, 0.2565, 0.1495]
    yaw: 2.963
    on: table
    mass: 0.075
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj28
    shape: cylinder
    radius: 0.0195
    height: 0.069
    position: [0.3395, 0.1905, 0.1345]
    yaw: -0.569
    on: table
    mass: 0.06
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj29
    shape: box
    size: [0.029, 0.029, 0.076]
    position: [0.364, -0.291, 0.138]
    yaw: 1.255
    on: table
    mass: 0.135
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj30
    shape: box
    size: [0.028, 0.03, 0.082]
    position: [0.4835, 0.245, 0.141]
    yaw: -1.378
    on: table
    mass: 0.105
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj31
    shape: box
    size: [0.041, 0.032, 0.103]
    position: [0.297, -0.322, 0.1515]
    yaw: 3.07
    on: table
    mass: 0.135
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj32
    shape: box
    size: [0.028, 0.037, 0.071]
    position: [0.287, 0.3265, 0.1355]
    yaw: 1.116
    on: table
    mass: 0.195
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj33
    shape: box
    size: [0.025, 0.038, 0.108]
    position: [0.4365, 0.242, 0.154]
    yaw: -1.183
    on: table
    mass: 0.145
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj34
    shape: cylinder
    radius: 0.0165
    height: 0.088
    position: [0.4815, -0.298, 0.144]
    yaw: 3.037
    on: table
    mass: 0.155
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj35
    shape: box
    size: [0.037, 0.036, 0.081]
    position: [0.4305, 0.0985, 0.1405]
    yaw: -3.082
    on: table
    mass: 0.13
    color: [0.6, 0.6, 0.6, 1]
goal:
  - (holding ?arm red)
