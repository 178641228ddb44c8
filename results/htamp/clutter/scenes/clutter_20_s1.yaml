name: clutter_20_s1_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 1, variant 1."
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
    position: [0.406, 0.007, 0.1525]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.036, 0.029, 0.109]
    position: [0.4525, 0.048, 0.1545]
    yaw: 0.724
    on: table
    mass: 0.17
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj02
    shape: cylinder
    radius: 0.018
    height: 0.118
    position: [0.393, 0.072, 0.159]
    yaw: 1.771
    on: table
    mass: 0.19
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj03
    shape: cylinder
    radius: 0.0135
    height: 0.094
    position: [0.3515, 0.025, 0.147]
    yaw: 2.819
    on: table
    mass: 0.085
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj04
    shape: box
    size: [0.038, 0.035, 0.087]
    position: [0.3565, -0.0365, 0.1435]
    yaw: -2.417185307
    on: table
    mass: 0.115
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj05
    shape: cylinder
    radius: 0.0155
    height: 0.112
    position: [0.4175, -0.05, 0.156]
    yaw: -1.370185307
    on: table
    mass: 0.08
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj06
    shape: box
    size: [0.035, 0.033, 0.113]
    position: [0.4675, -0.0135, 0.1565]
    yaw: -0.3231853072
    on: table
    mass: 0.065
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj07
    shape: cylinder
    radius: 0.017
    height: 0.066
    position: [0.4975, 0.453, 0.133]
    yaw: 1.783
    on: table
    mass: 0.195
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj08
    shape: cylinder
    radius: 0.021
    height: 0.064
    position: [0.511, -0.4405, 0.132]
    yaw: -1.362
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj09
    shape: cylinder
    radius: 0.017
    height: 0.073
    position: [0.4615, 0.4125, 0.1365]
    yaw: -2.664
    on: table
    mass: 0.095
    color: [0.9, 0.55, 0.2, 1]
  - name: obj10
    shape: box
    size: [0.028, 0.028, 0.07]
    position: [0.4345, -0.4345, 0.135]
    yaw: 0.219
    on: table
    mass: 0.055
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj11
    shape: box
    size: [0.032, 0.037, 0.067]
    position: [0.4865, -0.2205, 0.1335]
    yaw: 1.646
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj12
    shape: box
    size: [0.033, 0.038, 0.076]
    position: [0.4865, -0.336, 0.138]
    yaw: 1.763
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj13
    shape: box
    size: [0.032, 0.029, 0.08]
    position: [0.342, 0.326, 0.14]
    yaw: -1.486
    on: table
    mass: 0.16
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj14
    shape: cylinder
    radius: 0.014
    height: 0.068
    position: [0.456, -0.0685, 0.134]
    yaw: -2.047
    on: table
    mass: 0.08
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj15
    shape: cylinder
    radius: 0.017
    height: 0.103
    position: [0.275, -0.275, 0.1515]
    yaw: 1.881
    on: table
    mass: 0.165
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj16
    shape: cylinder
    radius: 0.019
    height: 0.065
    position: [0.3515, -0.2435, 0.1325]
    yaw: -2.784
    on: table
    mass: 0.095
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj17
    shape: box
    size: [0.041, 0.029, 0.064]
    position: [0.489, 0.219, 0.132]
    yaw: -1.008
    on: table
    mass: 0.095
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj18
    shape: cylinder
    radius: 0.0195
    height: 0.072
    position: [0.418, -0.1565, 0.136]
    yaw: -0.508
    on: table
    mass: 0.14
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj19
    shape: cylinder
    radius: 0.019
    height: 0.097
    position: [0.3245, -0.193, 0.1485]
    yaw: 1.353
    on: table
    mass: 0.17
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj20
    shape: cylinder
    radius: 0.0155
    height: 0.062
    position: [0.2465, 0.213, 0.131]
    yaw: 0.78
    on: table
    mass: 0.115
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
goal:
  - (holding ?arm red)
