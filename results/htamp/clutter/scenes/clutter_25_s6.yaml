name: clutter_25_s6
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 6."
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
    height: 0.109
    position: [0.385, -0.025, 0.1545]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.028, 0.026, 0.102]
    position: [0.4545, -0.022, 0.151]
    yaw: 0.04
    on: table
    mass: 0.18
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj02
    shape: cylinder
    radius: 0.0175
    height: 0.113
    position: [0.4305, 0.037, 0.1565]
    yaw: 0.938
    on: table
    mass: 0.11
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj03
    shape: box
    size: [0.026, 0.03, 0.087]
    position: [0.367, 0.0415, 0.1435]
    yaw: 1.836
    on: table
    mass: 0.135
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj04
    shape: box
    size: [0.035, 0.033, 0.086]
    position: [0.3195, 0.003, 0.143]
    yaw: 2.733
    on: table
    mass: 0.11
    color: [0.15, 0.65, 0.3, 1]
  - name: obj05
    shape: cylinder
    radius: 0.013
    height: 0.108
    position: [0.3235, -0.058, 0.154]
    yaw: -2.652185307
    on: table
    mass: 0.175
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj06
    shape: box
    size: [0.035, 0.035, 0.114]
    position: [0.3715, -0.0965, 0.157]
    yaw: -1.755185307
    on: table
    mass: 0.11
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj07
    shape: cylinder
    radius: 0.0155
    height: 0.11
    position: [0.433, -0.0805, 0.155]
    yaw: -0.8571853072
    on: table
    mass: 0.17
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj08
    shape: box
    size: [0.039, 0.035, 0.079]
    position: [0.4745, 0.437, 0.1395]
    yaw: 2.92
    on: table
    mass: 0.08
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj09
    shape: box
    size: [0.037, 0.026, 0.061]
    position: [0.506, -0.45, 0.1305]
    yaw: 0.924
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj10
    shape: box
    size: [0.03, 0.026, 0.077]
    position: [0.525, 0.4175, 0.1385]
    yaw: 1.49
    on: table
    mass: 0.06
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj11
    shape: box
    size: [0.031, 0.042, 0.074]
    position: [0.4285, -0.434, 0.137]
    yaw: 0.742
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj12
    shape: box
    size: [0.033, 0.026, 0.116]
    position: [0.2435, 0.1965, 0.158]
    yaw: 0.859
    on: table
    mass: 0.08
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj13
    shape: cylinder
    radius: 0.0175
    height: 0.1
    position: [0.4325, -0.1895, 0.15]
    yaw: -0.504
    on: table
    mass: 0.095
    color: [0.15, 0.65, 0.3, 1]
  - name: obj14
    shape: box
    size: [0.029, 0.032, 0.112]
    position: [0.491, -0.1195, 0.156]
    yaw: 0.387
    on: table
    mass: 0.185
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj15
    shape: box
    size: [0.032, 0.025, 0.061]
    position: [0.484, 0.1355, 0.1305]
    yaw: -1.548
    on: table
    mass: 0.195
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj16
    shape: box
    size: [0.029, 0.031, 0.109]
    position: [0.487, 0.183, 0.1545]
    yaw: -1.571
    on: table
    mass: 0.12
    color: [0.9, 0.55, 0.2, 1]
  - name: obj17
    shape: box
    size: [0.025, 0.034, 0.095]
    position: [0.419, -0.3295, 0.1475]
    yaw: 1.864
    on: table
    mass: 0.135
    color: [0.2, 0.45, 0.85, 1]
  - name: obj18
    shape: box
    size: [0.026, 0.026, 0.096]
    position: [0.495, -0.2545, 0.148]
    yaw: 0.448
    on: table
    mass: 0.175
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj19
    shape: cylinder
    radius: 0.0185
    height: 0.07
    position: [0.2535, -0.2525, 0.135]
    yaw: 2.891
    on: table
    mass: 0.085
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj20
    shape: cylinder
    radius: 0.015
    height: 0.066
    position: [0.494, 0.0275, 0.133]
    yaw: 2.192
    on: table
    mass: 0.06
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj21
    shape: cylinder
    radius: 0.02
    height: 0.086
    position: [0.2505, 0.308, 0.143]
    yaw: -1.909
    on: table
    mass: 0.175
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj22
    shape: cylinder
    radius: 0.013
    height: 0.064
    position: [0.443, -0.235, 0.132]
    yaw: -2.671
    on: table
    mass: 0.1
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj23
    shape: box
    size: [0.033, 0.036, 0.099]
    position: [0.4445, 0.336, 0.1495]
    yaw: 1.271
    on: table
    mass: 0.085
    color: [0.9, 0.55, 0.2, 1]
  - name: obj24
    shape: box
    size: [0.028, 0.033, 0.066]
    position: [0.452, 0.2245, 0.133]
    yaw: -0.805
    on: table
    mass: 0.135
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj25
    shape: box
    size: [0.026, 0.029, 0.094]
    position: [0.386, 0.252, 0.147]
    yaw: -1.517
    on: table
    mass: 0.13
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
goal:
  - (holding ?arm red)
