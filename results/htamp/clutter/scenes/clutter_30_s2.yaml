name: clutter_30_s2_v10
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 2, variant 10."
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
    height: 0.1
    position: [0.416, -0.001, 0.15]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.029, 0.035, 0.113]
    position: [0.4845, 0.0275, 0.1565]
    yaw: 0.391
    on: table
    mass: 0.19
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj02
    shape: box
    size: [0.034, 0.033, 0.096]
    position: [0.4375, 0.073, 0.148]
    yaw: 1.289
    on: table
    mass: 0.17
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj03
    shape: cylinder
    radius: 0.0135
    height: 0.096
    position: [0.374, 0.0585, 0.148]
    yaw: 2.186
    on: table
    mass: 0.155
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj04
    shape: box
    size: [0.034, 0.034, 0.108]
    position: [0.3395, 0.0035, 0.154]
    yaw: 3.084
    on: table
    mass: 0.185
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj05
    shape: box
    size: [0.035, 0.027, 0.119]
    position: [0.3635, -0.0595, 0.1595]
    yaw: -2.301185307
    on: table
    mass: 0.145
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj06
    shape: cylinder
    radius: 0.0145
    height: 0.087
    position: [0.429, -0.077, 0.1435]
    yaw: -1.404185307
    on: table
    mass: 0.06
    color: [0.9, 0.55, 0.2, 1]
    features: [small, light]
  - name: obj07
    shape: cylinder
    radius: 0.014
    height: 0.119
    position: [0.48, -0.0365, 0.1595]
    yaw: -0.5061853072
    on: table
    mass: 0.075
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj08
    shape: box
    size: [0.037, 0.033, 0.076]
    position: [0.5145, 0.425, 0.138]
    yaw: 0.622
    on: table
    mass: 0.18
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj09
    shape: box
    size: [0.029, 0.036, 0.079]
    position: [0.5085, -0.433, 0.1395]
    yaw: -2.07
    on: table
    mass: 0.195
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj10
    shape: box
    size: [0.027, 0.026, 0.073]
    position: [0.433, 0.4505, 0.1365]
    yaw: 2.266
    on: table
    mass: 0.115
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj11
    shape: cylinder
    radius: 0.016
    height: 0.066
    position: [0.419, -0.442, 0.133]
    yaw: 3.066
    on: table
    mass: 0.12
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj12
    shape: cylinder
    radius: 0.0175
    height: 0.071
    position: [0.458, 0.4165, 0.1355]
    yaw: -0.504
    on: table
    mass: 0.15
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj13
    shape: box
    size: [0.029, 0.035, 0.076]
    position: [0.4625, -0.418, 0.138]
    yaw: 2.542
    on: table
    mass: 0.09
    color: [0.95, 0.8, 0.15, 1]
  - name: obj14
    shape: cylinder
    radius: 0.016
    height: 0.078
    position: [0.479, 0.192, 0.139]
    yaw: -1.578
    on: table
    mass: 0.12
    color: [0.2, 0.7, 0.75, 1]
  - name: obj15
    shape: cylinder
    radius: 0.016
    height: 0.079
    position: [0.3615, -0.314, 0.1395]
    yaw: 1.241
    on: table
    mass: 0.1
    color: [0.9, 0.55, 0.2, 1]
  - name: obj16
    shape: box
    size: [0.037, 0.04, 0.099]
    position: [0.392, 0.247, 0.1495]
    yaw: 0.435
    on: table
    mass: 0.09
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj17
    shape: cylinder
    radius: 0.0125
    height: 0.09
    position: [0.377, 0.315, 0.145]
    yaw: -1.299
    on: table
    mass: 0.08
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj18
    shape: box
    size: [0.025, 0.037, 0.071]
    position: [0.244, -0.307, 0.1355]
    yaw: 0.348
    on: table
    mass: 0.175
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj19
    shape: cylinder
    radius: 0.016
    height: 0.062
    position: [0.4395, 0.156, 0.131]
    yaw: -1.473
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj20
    shape: box
    size: [0.037, 0.035, 0.096]
    position: [0.2715, 0.301, 0.148]
    yaw: 1.882
    on: table
    mass: 0.155
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj21
    shape: box
    size: [0.03, 0.036, 0.081]
    position: [0.471, -0.2705, 0.1405]
    yaw: 0.792
    on: table
    mass: 0.175
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj22
    shape: box
    size: [0.038, 0.041, 0.077]
    position: [0.457, 0.273, 0.1385]
    yaw: 1.47
    on: table
    mass: 0.075
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj23
    shape: cylinder
    radius: 0.0205
    height: 0.104
    position: [0.4455, -0.211, 0.152]
    yaw: -2.566
    on: table
    mass: 0.135
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj24
    shape: cylinder
    radius: 0.0185
    height: 0.1
    position: [0.298, -0.245, 0.15]
    yaw: 0.177
    on: table
    mass: 0.19
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj25
    shape: box
    size: [0.031, 0.031, 0.067]
    position: [0.3705, -0.166, 0.1335]
    yaw: -2.408
    on: table
    mass: 0.15
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj26
    shape: cylinder
    radius: 0.019
    height: 0.069
    position: [0.482, 0.1065, 0.1345]
    yaw: 2.146
    on: table
    mass: 0.12
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj27
    shape: cylinder
    radius: 0.018
    height: 0.108
    position: [0.436, -0.152, 0.154]
    yaw: 1.101
    on: table
    mass: 0.195
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj28
    shape: cylinder
    radius: 0.0135
    height: 0.079
    position: [0.417, 0.1885, 0.1395]
    yaw: -0.347
    on: table
    mass: 0.135
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj29
    shape: box
    size: [0.032, 0.038, 0.073]
    position: [0.4995, -0.196, 0.1365]
    yaw: 3.097
    on: table
    mass: 0.06
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj30
    shape: box
    size: [0.042, 0.026, 0.098]
    position: [0.3555, -0.25, 0.149]
    yaw: -1.753
    on: table
    mass: 0.08
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
goal:
  - (holding ?arm red)
