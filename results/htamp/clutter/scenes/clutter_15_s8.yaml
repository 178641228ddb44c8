name: clutter_15_s8_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 15 objects, side grasps only; seed 8, variant 1."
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
    height: 0.098
    position: [0.405, -0.019, 0.149]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.039, 0.036, 0.107]
    position: [0.4755, -0.005, 0.1535]
    yaw: 0.193
    on: table
    mass: 0.135
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj02
    shape: box
    size: [0.033, 0.032, 0.116]
    position: [0.4255, 0.04, 0.158]
    yaw: 1.24
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj03
    shape: box
    size: [0.03, 0.036, 0.098]
    position: [0.362, 0.0305, 0.149]
    yaw: 2.288
    on: table
    mass: 0.13
    color: [0.95, 0.8, 0.15, 1]
  - name: obj04
    shape: box
    size: [0.039, 0.026, 0.11]
    position: [0.342, -0.0315, 0.155]
    yaw: -2.948185307
    on: table
    mass: 0.06
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj05
    shape: cylinder
    radius: 0.0135
    height: 0.114
    position: [0.3835, -0.0815, 0.157]
    yaw: -1.901185307
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj06
    shape: cylinder
    radius: 0.014
    height: 0.098
    position: [0.445, -0.065, 0.149]
    yaw: -0.8541853072
    on: table
    mass: 0.195
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj07
    shape: cylinder
    radius: 0.0175
    height: 0.075
    position: [0.4405, 0.4255, 0.1375]
    yaw: 2.014
    on: table
    mass: 0.05
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj08
    shape: cylinder
    radius: 0.0155
    height: 0.077
    position: [0.496, -0.456, 0.1385]
    yaw: -1.712
    on: table
    mass: 0.09
    color: [0.2, 0.7, 0.75, 1]
  - name: obj09
    shape: cylinder
    radius: 0.0145
    height: 0.074
    position: [0.5065, 0.4225, 0.137]
    yaw: 0.757
    on: table
    mass: 0.08
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj10
    shape: box
    size: [0.034, 0.029, 0.073]
    position: [0.4515, -0.4275, 0.1365]
    yaw: -1.411
    on: table
    mass: 0.095
    color: [0.9, 0.55, 0.2, 1]
  - name: obj11
    shape: cylinder
    radius: 0.0165
    height: 0.092
    position: [0.4165, 0.2865, 0.146]
    yaw: -0.213
    on: table
    mass: 0.17
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj12
    shape: box
    size: [0.041, 0.032, 0.067]
    position: [0.296, -0.3195, 0.1335]
    yaw: -2.9
    on: table
    mass: 0.075
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj13
    shape: cylinder
    radius: 0.0195
    height: 0.109
    position: [0.321, 0.263, 0.1545]
    yaw: 2.412
    on: table
    mass: 0.105
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj14
    shape: box
    size: [0.031, 0.039, 0.101]
    position: [0.3975, -0.2795, 0.1505]
    yaw: -2.966
    on: table
    mass: 0.095
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj15
    shape: cylinder
    radius: 0.0185
    height: 0.073
    position: [0.2505, -0.176, 0.1365]
    yaw: -2.146
    on: table
    mass: 0.155
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
goal:
  - (holding ?arm red)
