name: clutter_20_s13
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 20 objects, side grasps only; seed 13."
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
    height: 0.103
    position: [0.391, -0.008, 0.1515]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.017
    height: 0.094
    position: [0.4505, 0.034, 0.147]
    yaw: 0.611
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj02
    shape: cylinder
    radius: 0.015
    height: 0.091
    position: [0.385, 0.0605, 0.1455]
    yaw: 1.658
    on: table
    mass: 0.11
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj03
    shape: box
    size: [0.03, 0.033, 0.088]
    position: [0.327, 0.022, 0.144]
    yaw: 2.706
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj04
    shape: cylinder
    radius: 0.0125
    height: 0.108
    position: [0.334, -0.048, 0.154]
    yaw: -2.530185307
    on: table
    mass: 0.125
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj05
    shape: box
    size: [0.038, 0.037, 0.109]
    position: [0.3975, -0.0795, 0.1545]
    yaw: -1.483185307
    on: table
    mass: 0.11
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj06
    shape: box
    size: [0.038, 0.04, 0.091]
    position: [0.4575, -0.039, 0.1455]
    yaw: -0.4361853072
    on: table
    mass: 0.14
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj07
    shape: box
    size: [0.033, 0.029, 0.066]
    position: [0.4555, 0.431, 0.133]
    yaw: 1.737
    on: table
    mass: 0.18
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj08
    shape: box
    size: [0.042, 0.028, 0.068]
    position: [0.488, -0.431, 0.134]
    yaw: -3.026
    on: table
    mass: 0.135
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj09
    shape: cylinder
    radius: 0.0185
    height: 0.074
    position: [0.5155, 0.435, 0.137]
    yaw: -1.187
    on: table
    mass: 0.115
    color: [0.55, 0.35, 0.75, 1]
  - name: obj10
    shape: cylinder
    radius: 0.0185
    height: 0.071
    position: [0.4195, -0.4435, 0.1355]
    yaw: -0.532
    on: table
    mass: 0.12
    color: [0.2, 0.7, 0.75, 1]
  - name: obj11
    shape: box
    size: [0.035, 0.026, 0.07]
    position: [0.3885, -0.3225, 0.135]
    yaw: -3.119
    on: table
    mass: 0.175
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj12
    shape: cylinder
    radius: 0.016
    height: 0.085
    position: [0.382, 0.1575, 0.1425]
    yaw: -0.106
    on: table
    mass: 0.095
    color: [0.45, 0.3, 0.2, 1]
  - name: obj13
    shape: box
    size: [0.027, 0.033, 0.109]
    position: [0.4625, -0.3335, 0.1545]
    yaw: -1.145
    on: table
    mass: 0.1
    color: [0.2, 0.45, 0.85, 1]
  - name: obj14
    shape: cylinder
    radius: 0.019
    height: 0.102
    position: [0.265, 0.147, 0.151]
    yaw: -0.482
    on: table
    mass: 0.18
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj15
    shape: cylinder
    radius: 0.014
    height: 0.065
    position: [0.5005, 0.314, 0.1325]
    yaw: -2.493
    on: table
    mass: 0.15
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj16
    shape: cylinder
    radius: 0.0125
    height: 0.066
    position: [0.415, 0.1025, 0.133]
    yaw: 0.757
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj17
    shape: box
    size: [0.027, 0.031, 0.075]
    position: [0.316, -0.235, 0.1375]
    yaw: -1.527
    on: table
    mass: 0.2
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj18
    shape: cylinder
    radius: 0.021
    height: 0.06
    position: [0.431, -0.266, 0.13]
    yaw: 0.734
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj19
    shape: cylinder
    radius: 0.0195
    height: 0.094
    position: [0.435, 0.2575, 0.147]
    yaw: -0.652
    on: table
    mass: 0.085
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj20
    shape: box
    size: [0.034, 0.036, 0.085]
    position: [0.3695, -0.2675, 0.1425]
    yaw: -1.639
    on: table
    mass: 0.065
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
goal:
  - (holding ?arm red)
