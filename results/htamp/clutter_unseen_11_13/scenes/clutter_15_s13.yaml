name: clutter_15_s13
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 15 objects, side grasps only; seed 13."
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
    position: [0.415, -0.018, 0.1485]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.017
    height: 0.1
    position: [0.4785, 0.0005, 0.15]
    yaw: 0.285
    on: table
    mass: 0.115
    color: [0.95, 0.8, 0.15, 1]
  - name: obj02
    shape: cylinder
    radius: 0.014
    height: 0.105
    position: [0.4295, 0.041, 0.1525]
    yaw: 1.333
    on: table
    mass: 0.055
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj03
    shape: cylinder
    radius: 0.02
    height: 0.096
    position: [0.365, 0.0295, 0.148]
    yaw: 2.38
    on: table
    mass: 0.1
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj04
    shape: cylinder
    radius: 0.018
    height: 0.111
    position: [0.3525, -0.0365, 0.1555]
    yaw: -2.856185307
    on: table
    mass: 0.18
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj05
    shape: box
    size: [0.026, 0.034, 0.094]
    position: [0.401, -0.0765, 0.147]
    yaw: -1.809185307
    on: table
    mass: 0.085
    color: [0.55, 0.35, 0.75, 1]
  - name: obj06
    shape: box
    size: [0.028, 0.036, 0.092]
    position: [0.4625, -0.0635, 0.146]
    yaw: -0.7621853072
    on: table
    mass: 0.13
    color: [0.6, 0.6, 0.6, 1]
  - name: obj07
    shape: cylinder
    radius: 0.0205
    height: 0.072
    position: [0.4955, 0.445, 0.136]
    yaw: -2.126
    on: table
    mass: 0.1
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj08
    shape: cylinder
    radius: 0.0205
    height: 0.062
    position: [0.489, -0.453, 0.131]
    yaw: 2.117
    on: table
    mass: 0.1
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj09
    shape: cylinder
    radius: 0.0145
    height: 0.068
    position: [0.4665, 0.4105, 0.134]
    yaw: 2.357
    on: table
    mass: 0.165
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj10
    shape: box
    size: [0.026, 0.034, 0.063]
    position: [0.4245, -0.416, 0.1315]
    yaw: 1.396
    on: table
    mass: 0.13
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj11
    shape: cylinder
    radius: 0.0155
    height: 0.112
    position: [0.4975, 0.2495, 0.156]
    yaw: 0.752
    on: table
    mass: 0.085
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj12
    shape: cylinder
    radius: 0.0205
    height: 0.116
    position: [0.446, 0.223, 0.158]
    yaw: 0.05
    on: table
    mass: 0.055
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj13
    shape: cylinder
    radius: 0.014
    height: 0.106
    position: [0.4865, -0.156, 0.153]
    yaw: -0.221
    on: table
    mass: 0.105
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj14
    shape: box
    size: [0.037, 0.027, 0.061]
    position: [0.432, 0.09, 0.1305]
    yaw: 1.712
    on: table
    mass: 0.135
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj15
    shape: box
    size: [0.04, 0.028, 0.101]
    position: [0.283, -0.2565, 0.1505]
    yaw: -1.932
    on: table
    mass: 0.19
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
