name: clutter_25_s10_v4
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 10, variant 4."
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
    position: [0.404, 0.025, 0.15]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.026, 0.032, 0.109]
    position: [0.467, 0.058, 0.1545]
    yaw: 0.483
    on: table
    mass: 0.06
    color: [0.6, 0.6, 0.6, 1]
    features: [light]
  - name: obj02
    shape: box
    size: [0.032, 0.034, 0.091]
    position: [0.418, 0.0985, 0.1455]
    yaw: 1.381
    on: table
    mass: 0.18
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj03
    shape: cylinder
    radius: 0.0135
    height: 0.112
    position: [0.359, 0.0775, 0.156]
    yaw: 2.278
    on: table
    mass: 0.145
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj04
    shape: box
    size: [0.027, 0.028, 0.09]
    position: [0.332, 0.0225, 0.145]
    yaw: -3.107185307
    on: table
    mass: 0.185
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj05
    shape: box
    size: [0.032, 0.031, 0.096]
    position: [0.3625, -0.0305, 0.148]
    yaw: -2.209185307
    on: table
    mass: 0.195
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj06
    shape: cylinder
    radius: 0.015
    height: 0.101
    position: [0.4225, -0.045, 0.1505]
    yaw: -1.312185307
    on: table
    mass: 0.175
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj07
    shape: cylinder
    radius: 0.0125
    height: 0.106
    position: [0.469, -0.0035, 0.153]
    yaw: -0.4141853072
    on: table
    mass: 0.06
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj08
    shape: box
    size: [0.034, 0.027, 0.067]
    position: [0.44, 0.4425, 0.1335]
    yaw: -2.644
    on: table
    mass: 0.155
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj09
    shape: cylinder
    radius: 0.017
    height: 0.066
    position: [0.5065, -0.418, 0.133]
    yaw: -0.624
    on: table
    mass: 0.11
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj10
    shape: box
    size: [0.026, 0.031, 0.068]
    position: [0.5185, 0.444, 0.134]
    yaw: 2.667
    on: table
    mass: 0.115
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj11
    shape: cylinder
    radius: 0.018
    height: 0.077
    position: [0.458, -0.4465, 0.1385]
    yaw: 0.377
    on: table
    mass: 0.085
    color: [0.6, 0.6, 0.6, 1]
  - name: obj12
    shape: cylinder
    radius: 0.0205
    height: 0.091
    position: [0.2725, -0.285, 0.1455]
    yaw: -1.829
    on: table
    mass: 0.12
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj13
    shape: box
    size: [0.042, 0.036, 0.074]
    position: [0.4775, -0.3145, 0.137]
    yaw: -0.013
    on: table
    mass: 0.175
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj14
    shape: box
    size: [0.031, 0.036, 0.063]
    position: [0.4455, -0.091, 0.1315]
    yaw: -1.29
    on: table
    mass: 0.165
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj15
    shape: box
    size: [0.036, 0.027, 0.094]
    position: [0.3615, 0.2255, 0.147]
    yaw: -1.821
    on: table
    mass: 0.09
    color: [0.2, 0.45, 0.85, 1]
  - name: obj16
    shape: box
    size: [0.034, 0.04, 0.099]
    position: [0.4525, -0.179, 0.1495]
    yaw: 2.934
    on: table
    mass: 0.2
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj17
    shape: box
    size: [0.03, 0.042, 0.08]
    position: [0.42, 0.2825, 0.14]
    yaw: 1.141
    on: table
    mass: 0.14
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj18
    shape: box
    size: [0.029, 0.026, 0.107]
    position: [0.324, -0.2645, 0.1535]
    yaw: 1.582
    on: table
    mass: 0.17
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj19
    shape: cylinder
    radius: 0.019
    height: 0.098
    position: [0.393, -0.285, 0.149]
    yaw: 0.604
    on: table
    mass: 0.17
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj20
    shape: box
    size: [0.032, 0.028, 0.112]
    position: [0.493, 0.2665, 0.156]
    yaw: 2.156
    on: table
    mass: 0.115
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj21
    shape: cylinder
    radius: 0.018
    height: 0.111
    position: [0.5005, -0.068, 0.1555]
    yaw: 0.941
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj22
    shape: box
    size: [0.033, 0.038, 0.072]
    position: [0.461, 0.1535, 0.136]
    yaw: -2.059
    on: table
    mass: 0.11
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj23
    shape: cylinder
    radius: 0.014
    height: 0.072
    position: [0.484, 0.3165, 0.136]
    yaw: 2.684
    on: table
    mass: 0.105
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj24
    shape: cylinder
    radius: 0.013
    height: 0.09
    position: [0.3765, -0.3445, 0.145]
    yaw: 1.451
    on: table
    mass: 0.13
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj25
    shape: cylinder
    radius: 0.013
    height: 0.065
    position: [0.4235, -0.2455, 0.1325]
    yaw: -2.713
    on: table
    mass: 0.055
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
goal:
  - (holding ?arm red)
