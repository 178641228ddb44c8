name: clutter_20_s16_v4
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 16, variant 4."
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
    height: 0.109
    position: [0.394, 0.024, 0.1545]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.04, 0.04, 0.089]
    position: [0.4675, 0.0275, 0.1445]
    yaw: 0.047
    on: table
    mass: 0.185
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj02
    shape: box
    size: [0.033, 0.035, 0.099]
    position: [0.424, 0.082, 0.1495]
    yaw: 1.094
    on: table
    mass: 0.195
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj03
    shape: cylinder
    radius: 0.0135
    height: 0.097
    position: [0.3565, 0.082, 0.1485]
    yaw: 2.142
    on: table
    mass: 0.09
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj04
    shape: box
    size: [0.026, 0.04, 0.092]
    position: [0.3285, 0.021, 0.146]
    yaw: -3.094185307
    on: table
    mass: 0.12
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj05
    shape: cylinder
    radius: 0.019
    height: 0.107
    position: [0.3595, -0.043, 0.1535]
    yaw: -2.047185307
    on: table
    mass: 0.195
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj06
    shape: cylinder
    radius: 0.017
    height: 0.095
    position: [0.4305, -0.033, 0.1475]
    yaw: -1.000185307
    on: table
    mass: 0.1
    color: [0.2, 0.7, 0.75, 1]
  - name: obj07
    shape: cylinder
    radius: 0.0185
    height: 0.061
    position: [0.4385, 0.437, 0.1305]
    yaw: 1.781
    on: table
    mass: 0.165
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj08
    shape: box
    size: [0.032, 0.032, 0.062]
    position: [0.5, -0.4365, 0.131]
    yaw: -1.869
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj09
    shape: box
    size: [0.035, 0.036, 0.078]
    position: [0.491, 0.4245, 0.139]
    yaw: 0.708
    on: table
    mass: 0.175
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj10
    shape: box
    size: [0.027, 0.039, 0.062]
    position: [0.456, -0.4315, 0.131]
    yaw: -0.481
    on: table
    mass: 0.115
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj11
    shape: cylinder
    radius: 0.0195
    height: 0.074
    position: [0.337, 0.336, 0.137]
    yaw: 0.578
    on: table
    mass: 0.095
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj12
    shape: cylinder
    radius: 0.019
    height: 0.094
    position: [0.4715, -0.175, 0.147]
    yaw: 3.023
    on: table
    mass: 0.12
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj13
    shape: cylinder
    radius: 0.0175
    height: 0.095
    position: [0.264, -0.291, 0.1475]
    yaw: -0.016
    on: table
    mass: 0.195
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj14
    shape: cylinder
    radius: 0.0145
    height: 0.108
    position: [0.4625, -0.273, 0.154]
    yaw: 3.079
    on: table
    mass: 0.18
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj15
    shape: box
    size: [0.034, 0.036, 0.115]
    position: [0.4825, -0.096, 0.1575]
    yaw: 0.579
    on: table
    mass: 0.15
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj16
    shape: box
    size: [0.041, 0.03, 0.093]
    position: [0.3955, -0.333, 0.1465]
    yaw: -1.585
    on: table
    mass: 0.175
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj17
    shape: cylinder
    radius: 0.02
    height: 0.102
    position: [0.472, -0.3205, 0.151]
    yaw: -1.284
    on: table
    mass: 0.055
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj18
    shape: cylinder
    radius: 0.0165
    height: 0.111
    position: [0.4175, 0.1925, 0.1555]
    yaw: -0.498
    on: table
    mass: 0.19
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj19
    shape: cylinder
    radius: 0.013
    height: 0.062
    position: [0.401, -0.198, 0.131]
    yaw: 0.604
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj20
    shape: box
    size: [0.035, 0.03, 0.078]
    position: [0.3925, 0.2995, 0.139]
    yaw: 1.441
    on: table
    mass: 0.135
    color: [0.6, 0.6, 0.6, 1]
goal:
  - (holding ?arm red)
