name: clutter_15_s12_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 15 objects, side grasps only; seed 12, variant 1."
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
    radius: 0.018
    height: 0.1
    position: [0.4, 0.009, 0.15]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0195
    height: 0.099
    position: [0.462, 0.0465, 0.1495]
    yaw: 0.541
    on: table
    mass: 0.145
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj02
    shape: box
    size: [0.03, 0.037, 0.12]
    position: [0.3985, 0.0795, 0.16]
    yaw: 1.589
    on: table
    mass: 0.155
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj03
    shape: box
    size: [0.036, 0.031, 0.098]
    position: [0.3345, 0.0455, 0.149]
    yaw: 2.636
    on: table
    mass: 0.2
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj04
    shape: box
    size: [0.037, 0.036, 0.107]
    position: [0.339, -0.0275, 0.1535]
    yaw: -2.600185307
    on: table
    mass: 0.165
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj05
    shape: box
    size: [0.034, 0.038, 0.1]
    position: [0.401, -0.0605, 0.15]
    yaw: -1.553185307
    on: table
    mass: 0.1
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj06
    shape: box
    size: [0.034, 0.031, 0.087]
    position: [0.4605, -0.0245, 0.1435]
    yaw: -0.5061853072
    on: table
    mass: 0.16
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj07
    shape: cylinder
    radius: 0.019
    height: 0.066
    position: [0.433, 0.4355, 0.133]
    yaw: 2.976
    on: table
    mass: 0.18
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj08
    shape: box
    size: [0.027, 0.028, 0.079]
    position: [0.487, -0.448, 0.1395]
    yaw: 2.947
    on: table
    mass: 0.165
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj09
    shape: cylinder
    radius: 0.013
    height: 0.063
    position: [0.522, 0.439, 0.1315]
    yaw: -0.61
    on: table
    mass: 0.135
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj10
    shape: box
    size: [0.032, 0.033, 0.061]
    position: [0.4415, -0.429, 0.1305]
    yaw: 2.287
    on: table
    mass: 0.195
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj11
    shape: cylinder
    radius: 0.0185
    height: 0.076
    position: [0.4865, -0.0755, 0.138]
    yaw: 0.497
    on: table
    mass: 0.1
    color: [0.55, 0.35, 0.75, 1]
  - name: obj12
    shape: box
    size: [0.029, 0.041, 0.104]
    position: [0.479, -0.1795, 0.152]
    yaw: 1.258
    on: table
    mass: 0.18
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj13
    shape: box
    size: [0.038, 0.038, 0.064]
    position: [0.2595, -0.166, 0.132]
    yaw: -2.932
    on: table
    mass: 0.175
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj14
    shape: cylinder
    radius: 0.019
    height: 0.087
    position: [0.3985, -0.221, 0.1435]
    yaw: -0.042
    on: table
    mass: 0.075
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj15
    shape: box
    size: [0.029, 0.036, 0.11]
    position: [0.428, 0.1685, 0.155]
    yaw: 2.937
    on: table
    mass: 0.17
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
