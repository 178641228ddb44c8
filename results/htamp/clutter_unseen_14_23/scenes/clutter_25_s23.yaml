name: clutter_25_s23
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 23."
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
    height: 0.108
    position: [0.419, 0.023, 0.154]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0125
    height: 0.1
    position: [0.486, 0.051, 0.15]
    yaw: 0.397
    on: table
    mass: 0.17
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj02
    shape: box
    size: [0.028, 0.035, 0.113]
    position: [0.4395, 0.0955, 0.1565]
    yaw: 1.295
    on: table
    mass: 0.105
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj03
    shape: cylinder
    radius: 0.016
    height: 0.088
    position: [0.376, 0.083, 0.144]
    yaw: 2.193
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
  - name: obj04
    shape: box
    size: [0.027, 0.033, 0.099]
    position: [0.348, 0.0265, 0.1495]
    yaw: 3.09
    on: table
    mass: 0.075
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj05
    shape: box
    size: [0.03, 0.032, 0.093]
    position: [0.3725, -0.0295, 0.1465]
    yaw: -2.295185307
    on: table
    mass: 0.075
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj06
    shape: box
    size: [0.028, 0.029, 0.093]
    position: [0.4315, -0.0495, 0.1465]
    yaw: -1.398185307
    on: table
    mass: 0.055
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj07
    shape: box
    size: [0.031, 0.03, 0.085]
    position: [0.4815, -0.011, 0.1425]
    yaw: -0.5001853072
    on: table
    mass: 0.175
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj08
    shape: box
    size: [0.042, 0.029, 0.074]
    position: [0.493, 0.4435, 0.137]
    yaw: 0.12
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj09
    shape: cylinder
    radius: 0.0145
    height: 0.075
    position: [0.5045, -0.449, 0.1375]
    yaw: 3
    on: table
    mass: 0.1
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj10
    shape: cylinder
    radius: 0.0155
    height: 0.074
    position: [0.4255, 0.4135, 0.137]
    yaw: 2.44
    on: table
    mass: 0.085
    color: [0.15, 0.65, 0.3, 1]
  - name: obj11
    shape: box
    size: [0.033, 0.035, 0.062]
    position: [0.46, -0.4345, 0.131]
    yaw: -0.491
    on: table
    mass: 0.095
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj12
    shape: cylinder
    radius: 0.0165
    height: 0.11
    position: [0.453, -0.2185, 0.155]
    yaw: -1.961
    on: table
    mass: 0.08
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj13
    shape: cylinder
    radius: 0.014
    height: 0.078
    position: [0.38, -0.194, 0.139]
    yaw: 1.437
    on: table
    mass: 0.07
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj14
    shape: cylinder
    radius: 0.021
    height: 0.083
    position: [0.4795, 0.1915, 0.1415]
    yaw: 1.202
    on: table
    mass: 0.18
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj15
    shape: cylinder
    radius: 0.0145
    height: 0.102
    position: [0.3815, 0.331, 0.151]
    yaw: -2.101
    on: table
    mass: 0.105
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj16
    shape: box
    size: [0.038, 0.037, 0.068]
    position: [0.3895, -0.294, 0.134]
    yaw: -2.233
    on: table
    mass: 0.09
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj17
    shape: box
    size: [0.026, 0.038, 0.098]
    position: [0.415, 0.1715, 0.149]
    yaw: -2.624
    on: table
    mass: 0.105
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj18
    shape: box
    size: [0.039, 0.026, 0.089]
    position: [0.4445, -0.167, 0.1445]
    yaw: 1.955
    on: table
    mass: 0.09
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj19
    shape: cylinder
    radius: 0.0175
    height: 0.063
    position: [0.4945, -0.2765, 0.1315]
    yaw: -1.781
    on: table
    mass: 0.18
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj20
    shape: cylinder
    radius: 0.0165
    height: 0.099
    position: [0.3265, -0.2855, 0.1495]
    yaw: 2.25
    on: table
    mass: 0.11
    color: [0.2, 0.7, 0.75, 1]
  - name: obj21
    shape: cylinder
    radius: 0.0165
    height: 0.119
    position: [0.3325, -0.2175, 0.1595]
    yaw: 3.08
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj22
    shape: box
    size: [0.029, 0.031, 0.061]
    position: [0.32, 0.2935, 0.1305]
    yaw: 0.442
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj23
    shape: box
    size: [0.036, 0.035, 0.112]
    position: [0.409, 0.263, 0.156]
    yaw: 0.25
    on: table
    mass: 0.085
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj24
    shape: box
    size: [0.029, 0.039, 0.104]
    position: [0.431, -0.327, 0.152]
    yaw: -0.484
    on: table
    mass: 0.155
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj25
    shape: cylinder
    radius: 0.019
    height: 0.112
    position: [0.354, 0.2545, 0.156]
    yaw: -2.393
    on: table
    mass: 0.12
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
goal:
  - (holding ?arm red)
