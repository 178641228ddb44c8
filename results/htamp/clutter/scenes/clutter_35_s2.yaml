name: clutter_35_s2_v4
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 2, variant 4."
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
    position: [0.418, 0.029, 0.154]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.03, 0.033, 0.11]
    position: [0.4745, 0.0745, 0.155]
    yaw: 0.679
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj02
    shape: box
    size: [0.029, 0.034, 0.103]
    position: [0.4175, 0.102, 0.1515]
    yaw: 1.576
    on: table
    mass: 0.065
    color: [0.2, 0.45, 0.85, 1]
    features: [light]
  - name: obj03
    shape: cylinder
    radius: 0.0165
    height: 0.11
    position: [0.361, 0.074, 0.155]
    yaw: 2.474
    on: table
    mass: 0.195
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj04
    shape: cylinder
    radius: 0.017
    height: 0.096
    position: [0.342, 0.011, 0.148]
    yaw: -2.912185307
    on: table
    mass: 0.175
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj05
    shape: box
    size: [0.027, 0.03, 0.088]
    position: [0.3885, -0.0335, 0.144]
    yaw: -2.014185307
    on: table
    mass: 0.095
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj06
    shape: box
    size: [0.028, 0.034, 0.109]
    position: [0.449, -0.035, 0.1545]
    yaw: -1.116185307
    on: table
    mass: 0.07
    color: [0.6, 0.6, 0.6, 1]
    features: [light]
  - name: obj07
    shape: cylinder
    radius: 0.014
    height: 0.091
    position: [0.4865, 0.014, 0.1455]
    yaw: -0.2191853072
    on: table
    mass: 0.185
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj08
    shape: box
    size: [0.028, 0.034, 0.062]
    position: [0.474, 0.418, 0.131]
    yaw: -2.644
    on: table
    mass: 0.16
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj09
    shape: box
    size: [0.039, 0.036, 0.065]
    position: [0.431, -0.439, 0.1325]
    yaw: 2.041
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj10
    shape: cylinder
    radius: 0.0205
    height: 0.072
    position: [0.4225, 0.4185, 0.136]
    yaw: -2.795
    on: table
    mass: 0.12
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj11
    shape: box
    size: [0.031, 0.027, 0.062]
    position: [0.5165, -0.4405, 0.131]
    yaw: -2.943
    on: table
    mass: 0.16
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj12
    shape: box
    size: [0.026, 0.038, 0.063]
    position: [0.517, 0.4335, 0.1315]
    yaw: -2.938
    on: table
    mass: 0.095
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj13
    shape: box
    size: [0.027, 0.034, 0.066]
    position: [0.4745, -0.415, 0.133]
    yaw: 1.281
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj14
    shape: cylinder
    radius: 0.0185
    height: 0.101
    position: [0.4635, -0.282, 0.1505]
    yaw: -2.811
    on: table
    mass: 0.07
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj15
    shape: box
    size: [0.035, 0.027, 0.067]
    position: [0.3655, 0.2845, 0.1335]
    yaw: 1.935
    on: table
    mass: 0.14
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj16
    shape: cylinder
    radius: 0.021
    height: 0.089
    position: [0.3455, -0.305, 0.1445]
    yaw: 0.446
    on: table
    mass: 0.11
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj17
    shape: cylinder
    radius: 0.0125
    height: 0.109
    position: [0.378, -0.223, 0.1545]
    yaw: -2.485
    on: table
    mass: 0.12
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj18
    shape: box
    size: [0.031, 0.035, 0.085]
    position: [0.432, -0.1235, 0.1425]
    yaw: -3.135
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
  - name: obj19
    shape: box
    size: [0.037, 0.025, 0.077]
    position: [0.4195, 0.2575, 0.1385]
    yaw: 2.093
    on: table
    mass: 0.14
    color: [0.6, 0.6, 0.6, 1]
  - name: obj20
    shape: cylinder
    radius: 0.0125
    height: 0.081
    position: [0.303, 0.2655, 0.1405]
    yaw: -2.912
    on: table
    mass: 0.185
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj21
    shape: box
    size: [0.031, 0.031, 0.078]
    position: [0.4615, -0.218, 0.139]
    yaw: 1.704
    on: table
    mass: 0.08
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj22
    shape: cylinder
    radius: 0.016
    height: 0.073
    position: [0.489, 0.1735, 0.1365]
    yaw: -0.394
    on: table
    mass: 0.11
    color: [0.15, 0.65, 0.3, 1]
  - name: obj23
    shape: cylinder
    radius: 0.013
    height: 0.108
    position: [0.417, 0.1425, 0.154]
    yaw: 1.384
    on: table
    mass: 0.07
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj24
    shape: cylinder
    radius: 0.0135
    height: 0.098
    position: [0.497, 0.286, 0.149]
    yaw: -0.89
    on: table
    mass: 0.065
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj25
    shape: box
    size: [0.03, 0.036, 0.11]
    position: [0.2785, -0.287, 0.155]
    yaw: -0.182
    on: table
    mass: 0.085
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj26
    shape: cylinder
    radius: 0.014
    height: 0.082
    position: [0.3805, -0.2665, 0.141]
    yaw: 2.662
    on: table
    mass: 0.085
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj27
    shape: cylinder
    radius: 0.018
    height: 0.085
    position: [0.301, 0.3135, 0.1425]
    yaw: 0.722
    on: table
    mass: 0.165
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj28
    shape: box
    size: [0.039, 0.041, 0.102]
    position: [0.3845, 0.2035, 0.151]
    yaw: -1
    on: table
    mass: 0.07
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj29
    shape: box
    size: [0.025, 0.035, 0.079]
    position: [0.2415, -0.138, 0.1395]
    yaw: -1.288
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj30
    shape: box
    size: [0.034, 0.037, 0.087]
    position: [0.489, 0.3335, 0.1435]
    yaw: -3.06
    on: table
    mass: 0.065
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj31
    shape: cylinder
    radius: 0.018
    height: 0.082
    position: [0.492, -0.099, 0.141]
    yaw: 2.006
    on: table
    mass: 0.195
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj32
    shape: cylinder
    radius: 0.018
    height: 0.098
    position: [0.396, 0.3295, 0.149]
    yaw: 2.915
    on: table
    mass: 0.12
    color: [0.55, 0.35, 0.75, 1]
  - name: obj33
    shape: cylinder
    radius: 0.021
    height: 0.094
    position: [0.241, -0.249, 0.147]
    yaw: -2.33
    on: table
    mass: 0.095
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj34
    shape: box
    size: [0.04, 0.031, 0.076]
    position: [0.452, -0.3315, 0.138]
    yaw: -1.85
    on: table
    mass: 0.08
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj35
    shape: cylinder
    radius: 0.016
    height: 0.113
    position: [0.408, -0.1915, 0.1565]
    yaw: -1.912
    on: table
    mass: 0.1
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
goal:
  - (holding ?arm red)
