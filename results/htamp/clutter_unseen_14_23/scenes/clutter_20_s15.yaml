name: clutter_20_s15
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 15."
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
    height: 0.096
    position: [0.401, 0.025, 0.148]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.028, 0.03, 0.085]
    position: [0.443, 0.067, 0.1425]
    yaw: 0.783
    on: table
    mass: 0.15
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj02
    shape: box
    size: [0.039, 0.025, 0.085]
    position: [0.384, 0.0885, 0.1425]
    yaw: 1.831
    on: table
    mass: 0.1
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj03
    shape: cylinder
    radius: 0.0195
    height: 0.093
    position: [0.34, 0.0415, 0.1465]
    yaw: 2.878
    on: table
    mass: 0.175
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj04
    shape: cylinder
    radius: 0.0185
    height: 0.109
    position: [0.354, -0.022, 0.1545]
    yaw: -2.358185307
    on: table
    mass: 0.19
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj05
    shape: cylinder
    radius: 0.0185
    height: 0.093
    position: [0.418, -0.0385, 0.1465]
    yaw: -1.311185307
    on: table
    mass: 0.17
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj06
    shape: cylinder
    radius: 0.018
    height: 0.109
    position: [0.4655, 0.0075, 0.1545]
    yaw: -0.2641853072
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj07
    shape: box
    size: [0.042, 0.036, 0.077]
    position: [0.4565, 0.445, 0.1385]
    yaw: 1.842
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj08
    shape: box
    size: [0.029, 0.034, 0.073]
    position: [0.5035, -0.446, 0.1365]
    yaw: 1.774
    on: table
    mass: 0.115
    color: [0.45, 0.3, 0.2, 1]
  - name: obj09
    shape: cylinder
    radius: 0.0185
    height: 0.062
    position: [0.519, 0.452, 0.131]
    yaw: 2.842
    on: table
    mass: 0.085
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj10
    shape: box
    size: [0.041, 0.026, 0.061]
    position: [0.426, -0.4435, 0.1305]
    yaw: 1.14
    on: table
    mass: 0.055
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj11
    shape: cylinder
    radius: 0.0205
    height: 0.098
    position: [0.4265, -0.142, 0.149]
    yaw: -1.851
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj12
    shape: box
    size: [0.025, 0.031, 0.094]
    position: [0.356, -0.2465, 0.147]
    yaw: 1.494
    on: table
    mass: 0.185
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj13
    shape: box
    size: [0.042, 0.029, 0.092]
    position: [0.434, -0.3295, 0.146]
    yaw: -1.158
    on: table
    mass: 0.06
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj14
    shape: box
    size: [0.037, 0.034, 0.087]
    position: [0.4895, 0.298, 0.1435]
    yaw: 0.926
    on: table
    mass: 0.08
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj15
    shape: cylinder
    radius: 0.021
    height: 0.105
    position: [0.254, 0.3225, 0.1525]
    yaw: -1.525
    on: table
    mass: 0.19
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj16
    shape: cylinder
    radius: 0.02
    height: 0.103
    position: [0.2655, 0.242, 0.1515]
    yaw: 2.038
    on: table
    mass: 0.135
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj17
    shape: cylinder
    radius: 0.019
    height: 0.102
    position: [0.329, -0.1995, 0.151]
    yaw: -1.637
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj18
    shape: cylinder
    radius: 0.018
    height: 0.066
    position: [0.4795, -0.185, 0.133]
    yaw: 0.437
    on: table
    mass: 0.08
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj19
    shape: box
    size: [0.038, 0.031, 0.074]
    position: [0.4645, -0.255, 0.137]
    yaw: 1.552
    on: table
    mass: 0.135
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj20
    shape: cylinder
    radius: 0.02
    height: 0.103
    position: [0.405, 0.295, 0.1515]
    yaw: 2.896
    on: table
    mass: 0.18
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
