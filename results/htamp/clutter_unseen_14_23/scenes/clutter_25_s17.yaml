name: clutter_25_s17
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 17."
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
    position: [0.388, -0.026, 0.1485]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.025, 0.028, 0.11]
    position: [0.451, -0.0055, 0.155]
    yaw: 0.317
    on: table
    mass: 0.145
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj02
    shape: cylinder
    radius: 0.016
    height: 0.097
    position: [0.412, 0.039, 0.1485]
    yaw: 1.215
    on: table
    mass: 0.05
    color: [0.2, 0.45, 0.85, 1]
    features: [light]
  - name: obj03
    shape: box
    size: [0.034, 0.027, 0.089]
    position: [0.351, 0.0355, 0.1445]
    yaw: 2.112
    on: table
    mass: 0.16
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj04
    shape: cylinder
    radius: 0.018
    height: 0.105
    position: [0.3125, -0.016, 0.1525]
    yaw: 3.01
    on: table
    mass: 0.115
    color: [0.9, 0.55, 0.2, 1]
  - name: obj05
    shape: box
    size: [0.027, 0.031, 0.091]
    position: [0.335, -0.077, 0.1455]
    yaw: -2.376185307
    on: table
    mass: 0.14
    color: [0.55, 0.35, 0.75, 1]
  - name: obj06
    shape: box
    size: [0.026, 0.034, 0.109]
    position: [0.3945, -0.0985, 0.1545]
    yaw: -1.478185307
    on: table
    mass: 0.135
    color: [0.15, 0.65, 0.3, 1]
  - name: obj07
    shape: box
    size: [0.027, 0.029, 0.117]
    position: [0.4435, -0.0625, 0.1585]
    yaw: -0.5801853072
    on: table
    mass: 0.12
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj08
    shape: cylinder
    radius: 0.021
    height: 0.075
    position: [0.4315, 0.452, 0.1375]
    yaw: -3.094
    on: table
    mass: 0.06
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj09
    shape: cylinder
    radius: 0.0195
    height: 0.072
    position: [0.5175, -0.432, 0.136]
    yaw: 0.255
    on: table
    mass: 0.145
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj10
    shape: box
    size: [0.026, 0.038, 0.071]
    position: [0.489, 0.4435, 0.1355]
    yaw: -0.918
    on: table
    mass: 0.085
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj11
    shape: cylinder
    radius: 0.018
    height: 0.065
    position: [0.4645, -0.4345, 0.1325]
    yaw: 3.136
    on: table
    mass: 0.055
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj12
    shape: cylinder
    radius: 0.015
    height: 0.072
    position: [0.4945, 0.0755, 0.136]
    yaw: -1.806
    on: table
    mass: 0.1
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj13
    shape: box
    size: [0.038, 0.031, 0.09]
    position: [0.3745, -0.2355, 0.145]
    yaw: 2.952
    on: table
    mass: 0.085
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj14
    shape: cylinder
    radius: 0.0155
    height: 0.068
    position: [0.501, 0.2155, 0.134]
    yaw: -1.205
    on: table
    mass: 0.125
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj15
    shape: cylinder
    radius: 0.015
    height: 0.106
    position: [0.333, -0.186, 0.153]
    yaw: -1.111
    on: table
    mass: 0.17
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj16
    shape: box
    size: [0.031, 0.035, 0.09]
    position: [0.434, 0.1285, 0.145]
    yaw: -2.75
    on: table
    mass: 0.18
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj17
    shape: cylinder
    radius: 0.0185
    height: 0.068
    position: [0.4245, -0.3065, 0.134]
    yaw: 0.355
    on: table
    mass: 0.13
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj18
    shape: box
    size: [0.031, 0.035, 0.119]
    position: [0.3255, -0.265, 0.1595]
    yaw: -1.419
    on: table
    mass: 0.185
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj19
    shape: box
    size: [0.041, 0.035, 0.096]
    position: [0.303, -0.311, 0.148]
    yaw: 2.929
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj20
    shape: cylinder
    radius: 0.019
    height: 0.118
    position: [0.499, -0.2925, 0.159]
    yaw: -0.36
    on: table
    mass: 0.105
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj21
    shape: box
    size: [0.026, 0.033, 0.109]
    position: [0.4905, -0.1055, 0.1545]
    yaw: -1.65
    on: table
    mass: 0.11
    color: [0.15, 0.65, 0.3, 1]
  - name: obj22
    shape: box
    size: [0.035, 0.033, 0.061]
    position: [0.4245, 0.279, 0.1305]
    yaw: -3.061
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj23
    shape: cylinder
    radius: 0.0205
    height: 0.104
    position: [0.3785, 0.231, 0.152]
    yaw: -0.837
    on: table
    mass: 0.11
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj24
    shape: box
    size: [0.027, 0.038, 0.107]
    position: [0.47, -0.221, 0.1535]
    yaw: -2.045
    on: table
    mass: 0.15
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj25
    shape: cylinder
    radius: 0.0155
    height: 0.116
    position: [0.413, -0.176, 0.158]
    yaw: 2.255
    on: table
    mass: 0.165
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
