name: clutter_20_s20
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 20."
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
    height: 0.11
    position: [0.401, 0.027, 0.155]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.033, 0.031, 0.093]
    position: [0.4535, 0.0705, 0.1465]
    yaw: 0.694
    on: table
    mass: 0.12
    color: [0.9, 0.55, 0.2, 1]
  - name: obj02
    shape: cylinder
    radius: 0.014
    height: 0.106
    position: [0.39, 0.0905, 0.153]
    yaw: 1.741
    on: table
    mass: 0.125
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj03
    shape: box
    size: [0.028, 0.036, 0.108]
    position: [0.3435, 0.048, 0.154]
    yaw: 2.788
    on: table
    mass: 0.15
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj04
    shape: box
    size: [0.034, 0.025, 0.102]
    position: [0.35, -0.0155, 0.151]
    yaw: -2.447185307
    on: table
    mass: 0.055
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj05
    shape: box
    size: [0.036, 0.032, 0.113]
    position: [0.412, -0.037, 0.1565]
    yaw: -1.400185307
    on: table
    mass: 0.08
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj06
    shape: box
    size: [0.033, 0.025, 0.113]
    position: [0.4595, 0.0055, 0.1565]
    yaw: -0.3531853072
    on: table
    mass: 0.195
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj07
    shape: box
    size: [0.029, 0.037, 0.075]
    position: [0.496, 0.4575, 0.1375]
    yaw: 1.542
    on: table
    mass: 0.13
    color: [0.45, 0.3, 0.2, 1]
  - name: obj08
    shape: box
    size: [0.032, 0.036, 0.063]
    position: [0.4985, -0.429, 0.1315]
    yaw: -2.847
    on: table
    mass: 0.15
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj09
    shape: box
    size: [0.027, 0.038, 0.068]
    position: [0.4515, 0.4185, 0.134]
    yaw: -2.725
    on: table
    mass: 0.195
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.019
    height: 0.06
    position: [0.4205, -0.4305, 0.13]
    yaw: 2.409
    on: table
    mass: 0.085
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj11
    shape: cylinder
    radius: 0.013
    height: 0.087
    position: [0.309, -0.2605, 0.1435]
    yaw: 2.799
    on: table
    mass: 0.135
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj12
    shape: cylinder
    radius: 0.0155
    height: 0.089
    position: [0.4635, -0.2585, 0.1445]
    yaw: 2.459
    on: table
    mass: 0.15
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj13
    shape: cylinder
    radius: 0.013
    height: 0.11
    position: [0.414, -0.3225, 0.155]
    yaw: 1.508
    on: table
    mass: 0.185
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj14
    shape: cylinder
    radius: 0.0195
    height: 0.077
    position: [0.4765, 0.2365, 0.1385]
    yaw: 1.591
    on: table
    mass: 0.19
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj15
    shape: box
    size: [0.025, 0.036, 0.114]
    position: [0.272, -0.206, 0.157]
    yaw: -0.086
    on: table
    mass: 0.135
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj16
    shape: box
    size: [0.039, 0.035, 0.115]
    position: [0.404, -0.118, 0.1575]
    yaw: -1.026
    on: table
    mass: 0.12
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj17
    shape: cylinder
    radius: 0.015
    height: 0.093
    position: [0.2935, -0.3195, 0.1465]
    yaw: -2.79
    on: table
    mass: 0.175
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj18
    shape: cylinder
    radius: 0.0145
    height: 0.104
    position: [0.49, 0.1465, 0.152]
    yaw: 0.728
    on: table
    mass: 0.11
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj19
    shape: cylinder
    radius: 0.013
    height: 0.075
    position: [0.46, -0.1205, 0.1375]
    yaw: 2.443
    on: table
    mass: 0.085
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj20
    shape: box
    size: [0.033, 0.041, 0.101]
    position: [0.378, -0.2615, 0.1505]
    yaw: 1.053
    on: table
    mass: 0.07
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
goal:
  - (holding ?arm red)
