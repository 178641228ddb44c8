name: clutter_35_s8_v20
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 8, variant 20."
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
    position: [0.398, 0, 0.151]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.029, 0.031, 0.105]
    position: [0.4695, 0.011, 0.1525]
    yaw: 0.155
    on: table
    mass: 0.195
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj02
    shape: cylinder
    radius: 0.0155
    height: 0.091
    position: [0.4315, 0.0585, 0.1455]
    yaw: 1.052
    on: table
    mass: 0.13
    color: [0.15, 0.65, 0.3, 1]
  - name: obj03
    shape: box
    size: [0.035, 0.029, 0.116]
    position: [0.3695, 0.071, 0.158]
    yaw: 1.95
    on: table
    mass: 0.09
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj04
    shape: cylinder
    radius: 0.0155
    height: 0.111
    position: [0.332, 0.02, 0.1555]
    yaw: 2.848
    on: table
    mass: 0.185
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj05
    shape: box
    size: [0.028, 0.026, 0.114]
    position: [0.341, -0.0395, 0.157]
    yaw: -2.538185307
    on: table
    mass: 0.18
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj06
    shape: box
    size: [0.026, 0.033, 0.1]
    position: [0.3935, -0.0665, 0.15]
    yaw: -1.640185307
    on: table
    mass: 0.09
    color: [0.2, 0.45, 0.85, 1]
  - name: obj07
    shape: cylinder
    radius: 0.0165
    height: 0.11
    position: [0.451, -0.0485, 0.155]
    yaw: -0.7431853072
    on: table
    mass: 0.17
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj08
    shape: box
    size: [0.033, 0.026, 0.072]
    position: [0.477, 0.4345, 0.136]
    yaw: -0.235
    on: table
    mass: 0.15
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj09
    shape: cylinder
    radius: 0.0135
    height: 0.068
    position: [0.487, -0.4525, 0.134]
    yaw: -1.611
    on: table
    mass: 0.095
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj10
    shape: box
    size: [0.034, 0.035, 0.068]
    position: [0.429, 0.452, 0.134]
    yaw: -0.148
    on: table
    mass: 0.095
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj11
    shape: cylinder
    radius: 0.017
    height: 0.063
    position: [0.444, -0.419, 0.1315]
    yaw: -1.738
    on: table
    mass: 0.18
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj12
    shape: box
    size: [0.039, 0.027, 0.069]
    position: [0.5215, 0.418, 0.1345]
    yaw: 1.479
    on: table
    mass: 0.105
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj13
    shape: box
    size: [0.033, 0.028, 0.07]
    position: [0.517, -0.4235, 0.135]
    yaw: -0.435
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj14
    shape: box
    size: [0.026, 0.029, 0.082]
    position: [0.364, -0.2895, 0.141]
    yaw: 2.614
    on: table
    mass: 0.135
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj15
    shape: box
    size: [0.039, 0.031, 0.098]
    position: [0.4475, 0.1075, 0.149]
    yaw: -2.112
    on: table
    mass: 0.115
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj16
    shape: cylinder
    radius: 0.015
    height: 0.106
    position: [0.429, 0.202, 0.153]
    yaw: -0.441
    on: table
    mass: 0.05
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj17
    shape: box
    size: [0.038, 0.038, 0.115]
    position: [0.4445, -0.219, 0.1575]
    yaw: 2.962
    on: table
    mass: 0.095
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj18
    shape: cylinder
    radius: 0.017
    height: 0.098
    position: [0.2395, -0.2445, 0.149]
    yaw: -0.139
    on: table
    mass: 0.085
    color: [0.95, 0.8, 0.15, 1]
  - name: obj19
    shape: cylinder
    radius: 0.013
    height: 0.107
    position: [0.3995, -0.3105, 0.1535]
    yaw: -2.038
    on: table
    mass: 0.11
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj20
    shape: cylinder
    radius: 0.0145
    height: 0.104
    position: [0.454, 0.2695, 0.152]
    yaw: 0.545
    on: table
    mass: 0.055
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj21
    shape: box
    size: [0.039, 0.03, 0.1]
    position: [0.287, -0.1975, 0.15]
    yaw: -2.106
    on: table
    mass: 0.115
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj22
    shape: box
    size: [0.027, 0.027, 0.087]
    position: [0.453, -0.1705, 0.1435]
    yaw: -0.99
    on: table
    mass: 0.17
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj23
    shape: cylinder
    radius: 0.021
    height: 0.11
    position: [0.2845, -0.2875, 0.155]
    yaw: 2.363
    on: table
    mass: 0.13
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj24
    shape: cylinder
    radius: 0.0165
    height: 0.069
    position: [0.4765, 0.3095, 0.1345]
    yaw: 0.321
    on: table
    mass: 0.055
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj25
    shape: cylinder
    radius: 0.017
    height: 0.061
    position: [0.3365, -0.3335, 0.1305]
    yaw: -2.934
    on: table
    mass: 0.065
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj26
    shape: box
    size: [0.035, 0.041, 0.119]
    position: [0.426, -0.1245, 0.1595]
    yaw: -0.105
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj27
    shape: cylinder
    radius: 0.02
    height: 0.068
    position: [0.371, -0.173, 0.134]
    yaw: -3.069
    on: table
    mass: 0.125
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj28
    shape: box
    size: [0.031, 0.029, 0.095]
    position: [0.4865, -0.0865, 0.1475]
    yaw: -0.874
    on: table
    mass: 0.125
    color: [0.95, 0.8, 0.15, 1]
  - name: obj29
    shape: cylinder
    radius: 0.0135
    height: 0.108
    position: [0.499, 0.1795, 0.154]
    yaw: 2.539
    on: table
    mass: 0.115
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj30
    shape: box
    size: [0.039, 0.033, 0.075]
    position: [0.391, 0.2575, 0.1375]
    yaw: -0.177
    on: table
    mass: 0.09
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj31
    shape: box
    size: [0.04, 0.04, 0.115]
    position: [0.4835, -0.3225, 0.1575]
    yaw: -2.313
    on: table
    mass: 0.06
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj32
    shape: box
    size: [0.036, 0.04, 0.114]
    position: [0.258, 0.3035, 0.157]
    yaw: -2.696
    on: table
    mass: 0.1
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj33
    shape: box
    size: [0.028, 0.038, 0.061]
    position: [0.4065, 0.305, 0.1305]
    yaw: 1
    on: table
    mass: 0.18
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj34
    shape: cylinder
    radius: 0.0195
    height: 0.1
    position: [0.49, -0.255, 0.15]
    yaw: 1.326
    on: table
    mass: 0.065
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj35
    shape: cylinder
    radius: 0.0125
    height: 0.108
    position: [0.4945, 0.102, 0.154]
    yaw: -2.62
    on: table
    mass: 0.05
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
goal:
  - (holding ?arm red)
