name: clutter_25_s7_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 7, variant 1."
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
    radius: 0.0185
    height: 0.105
    position: [0.404, 0.015, 0.1525]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.014
    height: 0.086
    position: [0.4605, 0.06, 0.143]
    yaw: 0.673
    on: table
    mass: 0.135
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj02
    shape: box
    size: [0.03, 0.036, 0.101]
    position: [0.404, 0.0945, 0.1505]
    yaw: 1.571
    on: table
    mass: 0.05
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj03
    shape: box
    size: [0.032, 0.035, 0.106]
    position: [0.3445, 0.0625, 0.153]
    yaw: 2.468
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj04
    shape: box
    size: [0.028, 0.034, 0.114]
    position: [0.3325, -0.0015, 0.157]
    yaw: -2.917185307
    on: table
    mass: 0.11
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj05
    shape: cylinder
    radius: 0.018
    height: 0.116
    position: [0.3695, -0.057, 0.158]
    yaw: -2.019185307
    on: table
    mass: 0.145
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj06
    shape: cylinder
    radius: 0.014
    height: 0.111
    position: [0.437, -0.054, 0.1555]
    yaw: -1.122185307
    on: table
    mass: 0.055
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj07
    shape: box
    size: [0.032, 0.026, 0.114]
    position: [0.4795, -0.002, 0.157]
    yaw: -0.2241853072
    on: table
    mass: 0.1
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj08
    shape: cylinder
    radius: 0.013
    height: 0.076
    position: [0.5225, 0.45, 0.138]
    yaw: -0.144
    on: table
    mass: 0.09
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj09
    shape: cylinder
    radius: 0.0185
    height: 0.077
    position: [0.4655, -0.4535, 0.1385]
    yaw: -0.412
    on: table
    mass: 0.19
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj10
    shape: box
    size: [0.034, 0.041, 0.079]
    position: [0.4345, 0.4275, 0.1395]
    yaw: 3.049
    on: table
    mass: 0.12
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj11
    shape: box
    size: [0.027, 0.03, 0.065]
    position: [0.516, -0.4215, 0.1325]
    yaw: 1.738
    on: table
    mass: 0.075
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj12
    shape: cylinder
    radius: 0.015
    height: 0.117
    position: [0.4165, -0.3335, 0.1585]
    yaw: -2.664
    on: table
    mass: 0.12
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj13
    shape: cylinder
    radius: 0.013
    height: 0.079
    position: [0.483, 0.2735, 0.1395]
    yaw: -0.966
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj14
    shape: box
    size: [0.04, 0.039, 0.071]
    position: [0.41, -0.275, 0.1355]
    yaw: -0.392
    on: table
    mass: 0.08
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj15
    shape: box
    size: [0.029, 0.038, 0.076]
    position: [0.4365, 0.196, 0.138]
    yaw: 2.68
    on: table
    mass: 0.065
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj16
    shape: cylinder
    radius: 0.0155
    height: 0.113
    position: [0.4835, 0.1225, 0.1565]
    yaw: -0.595
    on: table
    mass: 0.06
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj17
    shape: box
    size: [0.029, 0.041, 0.119]
    position: [0.4665, -0.193, 0.1595]
    yaw: 0.629
    on: table
    mass: 0.135
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj18
    shape: cylinder
    radius: 0.0195
    height: 0.109
    position: [0.488, -0.1265, 0.1545]
    yaw: 1.408
    on: table
    mass: 0.165
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj19
    shape: cylinder
    radius: 0.0155
    height: 0.084
    position: [0.486, 0.2155, 0.142]
    yaw: -0.639
    on: table
    mass: 0.195
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj20
    shape: box
    size: [0.037, 0.039, 0.097]
    position: [0.3135, 0.293, 0.1485]
    yaw: 2.647
    on: table
    mass: 0.105
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj21
    shape: cylinder
    radius: 0.018
    height: 0.1
    position: [0.3725, 0.1865, 0.15]
    yaw: 2.808
    on: table
    mass: 0.185
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj22
    shape: cylinder
    radius: 0.014
    height: 0.109
    position: [0.3755, -0.2365, 0.1545]
    yaw: 2.799
    on: table
    mass: 0.14
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj23
    shape: cylinder
    radius: 0.015
    height: 0.062
    position: [0.4265, -0.2085, 0.131]
    yaw: -1.669
    on: table
    mass: 0.1
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj24
    shape: cylinder
    radius: 0.019
    height: 0.097
    position: [0.418, 0.2925, 0.1485]
    yaw: -1.122
    on: table
    mass: 0.14
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj25
    shape: box
    size: [0.031, 0.029, 0.11]
    position: [0.369, -0.331, 0.155]
    yaw: 2.617
    on: table
    mass: 0.185
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
