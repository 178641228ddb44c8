name: clutter_25_s3_v2
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 3, variant 2."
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
    height: 0.107
    position: [0.413, 0, 0.1535]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.025, 0.035, 0.092]
    position: [0.4735, 0.0305, 0.146]
    yaw: 0.469
    on: table
    mass: 0.11
    color: [0.2, 0.45, 0.85, 1]
  - name: obj02
    shape: box
    size: [0.028, 0.028, 0.099]
    position: [0.427, 0.067, 0.1495]
    yaw: 1.366
    on: table
    mass: 0.14
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj03
    shape: cylinder
    radius: 0.0145
    height: 0.095
    position: [0.3705, 0.051, 0.1475]
    yaw: 2.264
    on: table
    mass: 0.075
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj04
    shape: cylinder
    radius: 0.0125
    height: 0.092
    position: [0.348, -0.0015, 0.146]
    yaw: -3.122185307
    on: table
    mass: 0.1
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj05
    shape: cylinder
    radius: 0.016
    height: 0.111
    position: [0.369, -0.057, 0.1555]
    yaw: -2.224185307
    on: table
    mass: 0.175
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj06
    shape: box
    size: [0.03, 0.029, 0.111]
    position: [0.431, -0.0715, 0.1555]
    yaw: -1.326185307
    on: table
    mass: 0.14
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj07
    shape: box
    size: [0.033, 0.027, 0.113]
    position: [0.4745, -0.028, 0.1565]
    yaw: -0.4291853072
    on: table
    mass: 0.105
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj08
    shape: cylinder
    radius: 0.0205
    height: 0.076
    position: [0.5195, 0.437, 0.138]
    yaw: 2.228
    on: table
    mass: 0.12
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj09
    shape: cylinder
    radius: 0.02
    height: 0.061
    position: [0.462, -0.431, 0.1305]
    yaw: -1.472
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.0175
    height: 0.06
    position: [0.437, 0.43, 0.13]
    yaw: -0.777
    on: table
    mass: 0.12
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj11
    shape: cylinder
    radius: 0.0175
    height: 0.075
    position: [0.5165, -0.4155, 0.1375]
    yaw: -0.853
    on: table
    mass: 0.19
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj12
    shape: cylinder
    radius: 0.0165
    height: 0.094
    position: [0.457, 0.145, 0.147]
    yaw: -0.953
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
  - name: obj13
    shape: box
    size: [0.025, 0.04, 0.093]
    position: [0.44, -0.1785, 0.1465]
    yaw: -0.975
    on: table
    mass: 0.07
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj14
    shape: box
    size: [0.029, 0.041, 0.109]
    position: [0.4825, 0.2915, 0.1545]
    yaw: 3.029
    on: table
    mass: 0.165
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj15
    shape: cylinder
    radius: 0.02
    height: 0.083
    position: [0.4355, 0.3265, 0.1415]
    yaw: 0.905
    on: table
    mass: 0.125
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj16
    shape: cylinder
    radius: 0.0155
    height: 0.103
    position: [0.2615, -0.2925, 0.1515]
    yaw: 2.519
    on: table
    mass: 0.135
    color: [0.55, 0.35, 0.75, 1]
  - name: obj17
    shape: cylinder
    radius: 0.019
    height: 0.083
    position: [0.304, -0.3155, 0.1415]
    yaw: -0.883
    on: table
    mass: 0.19
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj18
    shape: box
    size: [0.038, 0.032, 0.116]
    position: [0.4025, 0.2105, 0.158]
    yaw: -0.019
    on: table
    mass: 0.07
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj19
    shape: box
    size: [0.032, 0.026, 0.072]
    position: [0.4885, 0.2325, 0.136]
    yaw: -1.377
    on: table
    mass: 0.19
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj20
    shape: cylinder
    radius: 0.02
    height: 0.102
    position: [0.3625, 0.3375, 0.151]
    yaw: 1.461
    on: table
    mass: 0.15
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj21
    shape: cylinder
    radius: 0.0165
    height: 0.117
    position: [0.4855, -0.198, 0.1585]
    yaw: -1.257
    on: table
    mass: 0.065
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj22
    shape: box
    size: [0.036, 0.041, 0.078]
    position: [0.3405, -0.2275, 0.139]
    yaw: -0.156
    on: table
    mass: 0.12
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj23
    shape: cylinder
    radius: 0.0135
    height: 0.086
    position: [0.4575, -0.3195, 0.143]
    yaw: -0.433
    on: table
    mass: 0.17
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj24
    shape: cylinder
    radius: 0.016
    height: 0.092
    position: [0.4435, -0.127, 0.146]
    yaw: 1.591
    on: table
    mass: 0.16
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj25
    shape: box
    size: [0.031, 0.026, 0.107]
    position: [0.366, -0.312, 0.1535]
    yaw: 1.255
    on: table
    mass: 0.1
    color: [0.95, 0.8, 0.15, 1]
goal:
  - (holding ?arm red)
