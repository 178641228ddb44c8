name: clutter_15_s9_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 15 objects, side grasps only; seed 9, variant 1."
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
    position: [0.395, -0.009, 0.151]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.018
    height: 0.094
    position: [0.4685, 0.0115, 0.147]
    yaw: 0.274
    on: table
    mass: 0.185
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj02
    shape: box
    size: [0.039, 0.038, 0.102]
    position: [0.414, 0.065, 0.151]
    yaw: 1.321
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj03
    shape: box
    size: [0.033, 0.04, 0.107]
    position: [0.346, 0.039, 0.1535]
    yaw: 2.368
    on: table
    mass: 0.15
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj04
    shape: box
    size: [0.029, 0.029, 0.107]
    position: [0.327, -0.028, 0.1535]
    yaw: -2.868185307
    on: table
    mass: 0.07
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj05
    shape: cylinder
    radius: 0.0165
    height: 0.092
    position: [0.3765, -0.082, 0.146]
    yaw: -1.821185307
    on: table
    mass: 0.105
    color: [0.2, 0.7, 0.75, 1]
  - name: obj06
    shape: box
    size: [0.036, 0.031, 0.11]
    position: [0.4455, -0.058, 0.155]
    yaw: -0.7731853072
    on: table
    mass: 0.075
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj07
    shape: cylinder
    radius: 0.017
    height: 0.068
    position: [0.4975, 0.441, 0.134]
    yaw: 2.113
    on: table
    mass: 0.195
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj08
    shape: box
    size: [0.029, 0.033, 0.065]
    position: [0.509, -0.43, 0.1325]
    yaw: -1.48
    on: table
    mass: 0.16
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj09
    shape: cylinder
    radius: 0.0135
    height: 0.068
    position: [0.4175, 0.435, 0.134]
    yaw: 0.179
    on: table
    mass: 0.15
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.0165
    height: 0.066
    position: [0.44, -0.458, 0.133]
    yaw: -2.25
    on: table
    mass: 0.155
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj11
    shape: box
    size: [0.026, 0.028, 0.116]
    position: [0.382, 0.2665, 0.158]
    yaw: 0.066
    on: table
    mass: 0.145
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj12
    shape: cylinder
    radius: 0.0185
    height: 0.106
    position: [0.343, 0.3305, 0.153]
    yaw: 2.683
    on: table
    mass: 0.05
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj13
    shape: cylinder
    radius: 0.0135
    height: 0.111
    position: [0.314, 0.2355, 0.1555]
    yaw: -3.057
    on: table
    mass: 0.065
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj14
    shape: cylinder
    radius: 0.015
    height: 0.083
    position: [0.5, -0.0585, 0.1415]
    yaw: 0.864
    on: table
    mass: 0.2
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj15
    shape: cylinder
    radius: 0.02
    height: 0.102
    position: [0.444, 0.118, 0.151]
    yaw: 0.716
    on: table
    mass: 0.17
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
