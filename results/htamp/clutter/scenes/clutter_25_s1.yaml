name: clutter_25_s1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 25 objects, side grasps only; seed 1."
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
    height: 0.096
    position: [0.403, 0.001, 0.148]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.014
    height: 0.118
    position: [0.4705, 0.008, 0.159]
    yaw: 0.107
    on: table
    mass: 0.2
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj02
    shape: cylinder
    radius: 0.0155
    height: 0.099
    position: [0.4415, 0.062, 0.1495]
    yaw: 1.004
    on: table
    mass: 0.105
    color: [0.45, 0.3, 0.2, 1]
  - name: obj03
    shape: cylinder
    radius: 0.016
    height: 0.1
    position: [0.38, 0.068, 0.15]
    yaw: 1.902
    on: table
    mass: 0.185
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj04
    shape: cylinder
    radius: 0.0175
    height: 0.095
    position: [0.333, 0.026, 0.1475]
    yaw: 2.799
    on: table
    mass: 0.15
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj05
    shape: box
    size: [0.028, 0.025, 0.117]
    position: [0.3445, -0.035, 0.1585]
    yaw: -2.586185307
    on: table
    mass: 0.165
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj06
    shape: box
    size: [0.031, 0.026, 0.111]
    position: [0.3945, -0.0695, 0.1555]
    yaw: -1.688185307
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj07
    shape: box
    size: [0.031, 0.035, 0.091]
    position: [0.452, -0.049, 0.1455]
    yaw: -0.7911853072
    on: table
    mass: 0.125
    color: [0.95, 0.8, 0.15, 1]
  - name: obj08
    shape: box
    size: [0.033, 0.029, 0.076]
    position: [0.454, 0.428, 0.138]
    yaw: 1.25
    on: table
    mass: 0.07
    color: [0.6, 0.6, 0.6, 1]
    features: [light]
  - name: obj09
    shape: cylinder
    radius: 0.019
    height: 0.07
    position: [0.503, -0.4155, 0.135]
    yaw: 1.278
    on: table
    mass: 0.06
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj10
    shape: cylinder
    radius: 0.018
    height: 0.073
    position: [0.508, 0.4375, 0.1365]
    yaw: 0.523
    on: table
    mass: 0.165
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj11
    shape: box
    size: [0.026, 0.033, 0.079]
    position: [0.433, -0.429, 0.1395]
    yaw: 1.841
    on: table
    mass: 0.17
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj12
    shape: box
    size: [0.033, 0.026, 0.066]
    position: [0.2505, -0.261, 0.133]
    yaw: 1.498
    on: table
    mass: 0.085
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj13
    shape: box
    size: [0.029, 0.033, 0.077]
    position: [0.454, -0.2575, 0.1385]
    yaw: 1.542
    on: table
    mass: 0.175
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj14
    shape: cylinder
    radius: 0.0155
    height: 0.113
    position: [0.4365, -0.1265, 0.1565]
    yaw: -2.044
    on: table
    mass: 0.11
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj15
    shape: box
    size: [0.04, 0.036, 0.069]
    position: [0.4585, 0.3125, 0.1345]
    yaw: 0.279
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj16
    shape: cylinder
    radius: 0.013
    height: 0.099
    position: [0.296, -0.2545, 0.1495]
    yaw: 2.034
    on: table
    mass: 0.055
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj17
    shape: box
    size: [0.036, 0.04, 0.064]
    position: [0.361, 0.3245, 0.132]
    yaw: -0.163
    on: table
    mass: 0.075
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj18
    shape: box
    size: [0.027, 0.033, 0.112]
    position: [0.48, 0.0945, 0.156]
    yaw: -1.664
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj19
    shape: box
    size: [0.032, 0.037, 0.075]
    position: [0.479, -0.3125, 0.1375]
    yaw: -1.395
    on: table
    mass: 0.12
    color: [0.15, 0.65, 0.3, 1]
  - name: obj20
    shape: cylinder
    radius: 0.015
    height: 0.065
    position: [0.437, 0.171, 0.1325]
    yaw: 1.896
    on: table
    mass: 0.195
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj21
    shape: cylinder
    radius: 0.0185
    height: 0.1
    position: [0.2535, 0.164, 0.15]
    yaw: -1.511
    on: table
    mass: 0.095
    color: [0.55, 0.35, 0.75, 1]
  - name: obj22
    shape: cylinder
    radius: 0.0185
    height: 0.066
    position: [0.3205, -0.1535, 0.133]
    yaw: -2.123
    on: table
    mass: 0.17
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj23
    shape: cylinder
    radius: 0.0175
    height: 0.068
    position: [0.396, -0.1685, 0.134]
    yaw: -2.44
    on: table
    mass: 0.07
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj24
    shape: cylinder
    radius: 0.018
    height: 0.061
    position: [0.492, -0.1885, 0.1305]
    yaw: -0.671
    on: table
    mass: 0.145
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj25
    shape: cylinder
    radius: 0.02
    height: 0.092
    position: [0.2965, 0.318, 0.146]
    yaw: 0.24
    on: table
    mass: 0.175
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
