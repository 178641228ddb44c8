name: clutter_15_s8
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 15 objects, side grasps only; seed 8."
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
    radius: 0.0195
    height: 0.097
    position: [0.406, 0.012, 0.1485]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.03, 0.034, 0.115]
    position: [0.448, 0.0585, 0.1575]
    yaw: 0.835
    on: table
    mass: 0.15
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj02
    shape: box
    size: [0.029, 0.028, 0.091]
    position: [0.3875, 0.07, 0.1455]
    yaw: 1.882
    on: table
    mass: 0.15
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj03
    shape: cylinder
    radius: 0.016
    height: 0.094
    position: [0.3445, 0.025, 0.147]
    yaw: 2.93
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
  - name: obj04
    shape: box
    size: [0.039, 0.038, 0.093]
    position: [0.359, -0.04, 0.1465]
    yaw: -2.306185307
    on: table
    mass: 0.11
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj05
    shape: cylinder
    radius: 0.0125
    height: 0.103
    position: [0.4245, -0.046, 0.1515]
    yaw: -1.259185307
    on: table
    mass: 0.135
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj06
    shape: box
    size: [0.029, 0.026, 0.089]
    position: [0.4685, -0.0015, 0.1445]
    yaw: -0.2121853072
    on: table
    mass: 0.09
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj07
    shape: box
    size: [0.036, 0.038, 0.063]
    position: [0.4895, 0.428, 0.1315]
    yaw: 2.763
    on: table
    mass: 0.06
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj08
    shape: box
    size: [0.026, 0.026, 0.075]
    position: [0.419, -0.418, 0.1375]
    yaw: 1.959
    on: table
    mass: 0.175
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj09
    shape: box
    size: [0.04, 0.038, 0.077]
    position: [0.4285, 0.428, 0.1385]
    yaw: 1.84
    on: table
    mass: 0.18
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.0195
    height: 0.066
    position: [0.469, -0.4255, 0.133]
    yaw: -2.201
    on: table
    mass: 0.14
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj11
    shape: box
    size: [0.033, 0.033, 0.098]
    position: [0.491, 0.2705, 0.149]
    yaw: 0.823
    on: table
    mass: 0.18
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj12
    shape: cylinder
    radius: 0.0175
    height: 0.096
    position: [0.406, 0.3265, 0.148]
    yaw: 0.322
    on: table
    mass: 0.06
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj13
    shape: box
    size: [0.04, 0.03, 0.106]
    position: [0.3425, -0.2085, 0.153]
    yaw: -2.561
    on: table
    mass: 0.185
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj14
    shape: cylinder
    radius: 0.02
    height: 0.109
    position: [0.416, 0.27, 0.1545]
    yaw: -1.494
    on: table
    mass: 0.16
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj15
    shape: box
    size: [0.035, 0.03, 0.062]
    position: [0.481, -0.1965, 0.131]
    yaw: 0.378
    on: table
    mass: 0.1
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
goal:
  - (holding ?arm red)
