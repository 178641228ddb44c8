name: clutter_30_s4_v15
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 4, variant 15."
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
    radius: 0.021
    height: 0.108
    position: [0.384, 0.016, 0.154]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.028, 0.026, 0.118]
    position: [0.458, 0.016, 0.159]
    yaw: 0.002
    on: table
    mass: 0.13
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj02
    shape: box
    size: [0.032, 0.032, 0.115]
    position: [0.4305, 0.075, 0.1575]
    yaw: 0.9
    on: table
    mass: 0.055
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj03
    shape: box
    size: [0.035, 0.036, 0.117]
    position: [0.3665, 0.091, 0.1585]
    yaw: 1.797
    on: table
    mass: 0.07
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj04
    shape: cylinder
    radius: 0.0125
    height: 0.099
    position: [0.317, 0.048, 0.1495]
    yaw: 2.695
    on: table
    mass: 0.165
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj05
    shape: box
    size: [0.028, 0.028, 0.098]
    position: [0.3185, -0.016, 0.149]
    yaw: -2.690185307
    on: table
    mass: 0.15
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj06
    shape: cylinder
    radius: 0.015
    height: 0.102
    position: [0.3665, -0.061, 0.151]
    yaw: -1.793185307
    on: table
    mass: 0.055
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj07
    shape: cylinder
    radius: 0.014
    height: 0.112
    position: [0.431, -0.0425, 0.156]
    yaw: -0.8951853072
    on: table
    mass: 0.195
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj08
    shape: cylinder
    radius: 0.013
    height: 0.07
    position: [0.517, 0.4115, 0.135]
    yaw: -0.792
    on: table
    mass: 0.155
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj09
    shape: box
    size: [0.037, 0.039, 0.076]
    position: [0.426, -0.43, 0.138]
    yaw: 1.33
    on: table
    mass: 0.135
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj10
    shape: cylinder
    radius: 0.018
    height: 0.069
    position: [0.473, 0.4405, 0.1345]
    yaw: 3.058
    on: table
    mass: 0.1
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj11
    shape: box
    size: [0.027, 0.03, 0.066]
    position: [0.4895, -0.4205, 0.133]
    yaw: -2.579
    on: table
    mass: 0.1
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj12
    shape: cylinder
    radius: 0.019
    height: 0.064
    position: [0.425, 0.4345, 0.132]
    yaw: 2.049
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj13
    shape: cylinder
    radius: 0.019
    height: 0.068
    position: [0.5195, -0.4555, 0.134]
    yaw: -1.593
    on: table
    mass: 0.095
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj14
    shape: cylinder
    radius: 0.0135
    height: 0.069
    position: [0.2365, -0.2935, 0.1345]
    yaw: 2.27
    on: table
    mass: 0.16
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj15
    shape: cylinder
    radius: 0.017
    height: 0.072
    position: [0.332, -0.148, 0.136]
    yaw: 1.876
    on: table
    mass: 0.125
    color: [0.2, 0.45, 0.85, 1]
  - name: obj16
    shape: cylinder
    radius: 0.0175
    height: 0.066
    position: [0.3305, -0.263, 0.133]
    yaw: -0.174
    on: table
    mass: 0.17
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj17
    shape: box
    size: [0.03, 0.034, 0.06]
    position: [0.396, -0.139, 0.13]
    yaw: 1.794
    on: table
    mass: 0.155
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj18
    shape: box
    size: [0.031, 0.032, 0.111]
    position: [0.2745, -0.1975, 0.1555]
    yaw: 0.608
    on: table
    mass: 0.095
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj19
    shape: box
    size: [0.032, 0.033, 0.066]
    position: [0.4825, -0.1055, 0.133]
    yaw: -0.337
    on: table
    mass: 0.065
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj20
    shape: cylinder
    radius: 0.0185
    height: 0.075
    position: [0.453, 0.182, 0.1375]
    yaw: 2.478
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
  - name: obj21
    shape: cylinder
    radius: 0.0145
    height: 0.098
    position: [0.394, -0.2055, 0.149]
    yaw: -1.274
    on: table
    mass: 0.06
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj22
    shape: box
    size: [0.037, 0.028, 0.097]
    position: [0.2785, -0.315, 0.1485]
    yaw: 2.663
    on: table
    mass: 0.08
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj23
    shape: box
    size: [0.036, 0.037, 0.08]
    position: [0.4775, 0.247, 0.14]
    yaw: -3.08
    on: table
    mass: 0.055
    color: [0.6, 0.6, 0.6, 1]
    features: [light]
  - name: obj24
    shape: cylinder
    radius: 0.018
    height: 0.078
    position: [0.4585, -0.236, 0.139]
    yaw: 0.062
    on: table
    mass: 0.165
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj25
    shape: cylinder
    radius: 0.014
    height: 0.091
    position: [0.4855, 0.335, 0.1455]
    yaw: 0.207
    on: table
    mass: 0.05
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj26
    shape: cylinder
    radius: 0.021
    height: 0.077
    position: [0.4255, -0.327, 0.1385]
    yaw: -2.488
    on: table
    mass: 0.055
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj27
    shape: box
    size: [0.037, 0.037, 0.078]
    position: [0.3895, 0.322, 0.139]
    yaw: 0.57
    on: table
    mass: 0.06
    color: [0.6, 0.6, 0.6, 1]
    features: [light]
  - name: obj28
    shape: box
    size: [0.035, 0.037, 0.061]
    position: [0.3545, -0.3145, 0.1305]
    yaw: 2.86
    on: table
    mass: 0.145
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj29
    shape: cylinder
    radius: 0.016
    height: 0.068
    position: [0.4075, -0.252, 0.134]
    yaw: 0.565
    on: table
    mass: 0.195
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj30
    shape: box
    size: [0.028, 0.025, 0.068]
    position: [0.4945, -0.0425, 0.134]
    yaw: 0.479
    on: table
    mass: 0.055
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
goal:
  - (holding ?arm red)
