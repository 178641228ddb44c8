name: clutter_40_s19_v7
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 40 objects, side grasps only; seed 19, variant 7."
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
    height: 0.1
    position: [0.407, 0.021, 0.15]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.016
    height: 0.113
    position: [0.4675, 0.0505, 0.1565]
    yaw: 0.456
    on: table
    mass: 0.125
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj02
    shape: box
    size: [0.033, 0.026, 0.098]
    position: [0.423, 0.093, 0.149]
    yaw: 1.353
    on: table
    mass: 0.09
    color: [0.15, 0.65, 0.3, 1]
  - name: obj03
    shape: cylinder
    radius: 0.0145
    height: 0.105
    position: [0.3655, 0.0725, 0.1525]
    yaw: 2.251
    on: table
    mass: 0.06
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj04
    shape: box
    size: [0.026, 0.028, 0.117]
    position: [0.3385, 0.0205, 0.1585]
    yaw: -3.135185307
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj05
    shape: box
    size: [0.032, 0.031, 0.106]
    position: [0.363, -0.035, 0.153]
    yaw: -2.237185307
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj06
    shape: box
    size: [0.034, 0.03, 0.113]
    position: [0.423, -0.048, 0.1565]
    yaw: -1.339185307
    on: table
    mass: 0.055
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj07
    shape: box
    size: [0.033, 0.025, 0.086]
    position: [0.4715, -0.0095, 0.143]
    yaw: -0.4421853072
    on: table
    mass: 0.065
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj08
    shape: cylinder
    radius: 0.0125
    height: 0.069
    position: [0.4755, 0.4575, 0.1345]
    yaw: -1.354
    on: table
    mass: 0.16
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj09
    shape: box
    size: [0.037, 0.031, 0.07]
    position: [0.471, -0.423, 0.135]
    yaw: 2.405
    on: table
    mass: 0.175
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.013
    height: 0.075
    position: [0.415, 0.4215, 0.1375]
    yaw: -1.694
    on: table
    mass: 0.07
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj11
    shape: box
    size: [0.029, 0.027, 0.079]
    position: [0.4265, -0.442, 0.1395]
    yaw: -0.757
    on: table
    mass: 0.095
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj12
    shape: cylinder
    radius: 0.016
    height: 0.073
    position: [0.524, 0.4495, 0.1365]
    yaw: 1.612
    on: table
    mass: 0.14
    color: [0.55, 0.35, 0.75, 1]
  - name: obj13
    shape: cylinder
    radius: 0.0185
    height: 0.072
    position: [0.5215, -0.454, 0.136]
    yaw: -0.752
    on: table
    mass: 0.19
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj14
    shape: cylinder
    radius: 0.0145
    height: 0.107
    position: [0.3245, -0.3155, 0.1535]
    yaw: -1.209
    on: table
    mass: 0.135
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj15
    shape: cylinder
    radius: 0.0155
    height: 0.082
    position: [0.452, 0.1735, 0.141]
    yaw: 1.028
    on: table
    mass: 0.09
    color: [0.55, 0.35, 0.75, 1]
  - name: obj16
    shape: box
    size: [0.03, 0.028, 0.075]
    position: [0.465, -0.3205, 0.1375]
    yaw: -1.976
    on: table
    mass: 0.175
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj17
    shape: box
    size: [0.034, 0.035, 0.097]
    position: [0.42, -0.161, 0.1485]
    yaw: 0.784
    on: table
    mass: 0.06
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj18
    shape: box
    size: [0.031, 0.039, 0.074]
    position: [0.2705, -0.2965, 0.137]
    yaw: 0.038
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj19
    shape: box
    size: [0.029, 0.036, 0.075]
    position: [0.4695, -0.204, 0.1375]
    yaw: 1.062
    on: table
    mass: 0.175
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj20
    shape: cylinder
    radius: 0.0155
    height: 0.098
    position: [0.4215, -0.317, 0.149]
    yaw: 0.08
    on: table
    mass: 0.18
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj21
    shape: cylinder
    radius: 0.02
    height: 0.087
    position: [0.308, -0.251, 0.1435]
    yaw: 0.131
    on: table
    mass: 0.09
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj22
    shape: box
    size: [0.032, 0.032, 0.111]
    position: [0.254, 0.3355, 0.1555]
    yaw: -1.565
    on: table
    mass: 0.13
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj23
    shape: cylinder
    radius: 0.0135
    height: 0.111
    position: [0.429, 0.3005, 0.1555]
    yaw: -0.895
    on: table
    mass: 0.07
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj24
    shape: box
    size: [0.035, 0.037, 0.082]
    position: [0.3815, -0.1995, 0.141]
    yaw: 2.742
    on: table
    mass: 0.105
    color: [0.6, 0.6, 0.6, 1]
  - name: obj25
    shape: cylinder
    radius: 0.0165
    height: 0.104
    position: [0.472, -0.059, 0.152]
    yaw: 1.164
    on: table
    mass: 0.095
    color: [0.95, 0.8, 0.15, 1]
  - name: obj26
    shape: box
    size: [0.029, 0.028, 0.11]
    position: [0.3695, -0.146, 0.155]
    yaw: -1.072
    on: table
    mass: 0.13
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj27
    shape: cylinder
    radius: 0.015
    height: 0.073
    position: [0.294, 0.292, 0.1365]
    yaw: 2.785
    on: table
    mass: 0.16
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj28
    shape: box
    size: [0.038, 0.029, 0.118]
    position: [0.496, -0.136, 0.159]
    yaw: -2.926
    on: table
    mass: 0.065
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj29
    shape: cylinder
    radius: 0.0205
    height: 0.088
    position: [0.4695, 0.254, 0.144]
    yaw: 2.982
    on: table
    mass: 0.185
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj30
    shape: box
    size: [0.038, 0.038, 0.113]
    position: [0.373, 0.2345, 0.1565]
    yaw: 2.212
    on: table
    mass: 0.175
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj31
    shape: cylinder
    radius: 0.0165
    height: 0.099
    position: [0.363, -0.2515, 0.1495]
    yaw: 1.964
    on: table
    mass: 0.185
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj32
    shape: box
    size: [0.031, 0.026, 0.09]
    position: [0.481, 0.3375, 0.145]
    yaw: 1.491
    on: table
    mass: 0.14
    color: [0.2, 0.45, 0.85, 1]
  - name: obj33
    shape: box
    size: [0.031, 0.039, 0.118]
    position: [0.3935, 0.1645, 0.159]
    yaw: -2.029
    on: table
    mass: 0.13
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj34
    shape: box
    size: [0.035, 0.028, 0.082]
    position: [0.477, -0.265, 0.141]
    yaw: 1.996
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
  - name: obj35
    shape: box
    size: [0.035, 0.038, 0.091]
    position: [0.389, 0.3365, 0.1455]
    yaw: 1.34
    on: table
    mass: 0.185
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj36
    shape: cylinder
    radius: 0.0175
    height: 0.099
    position: [0.482, 0.1195, 0.1495]
    yaw: -2.243
    on: table
    mass: 0.105
    color: [0.95, 0.8, 0.15, 1]
  - name: obj37
    shape: cylinder
    radius: 0.015
    height: 0.066
    position: [0.3135, 0.329, 0.133]
    yaw: -1.891
    on: table
    mass: 0.145
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj38
    shape: cylinder
    radius: 0.013
    height: 0.106
    position: [0.493, 0.2085, 0.153]
    yaw: 1.702
    on: table
    mass: 0.12
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj39
    shape: cylinder
    radius: 0.018
    height: 0.065
    position: [0.42, -0.245, 0.1325]
    yaw: -1.048
    on: table
    mass: 0.06
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj40
    shape: box
    size: [0.04, 0.027, 0.103]
    position: [0.4065, -0.0995, 0.1515]
    yaw: -2.013
    on: table
    mass: 0.1
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
goal:
  - (holding ?arm red)
