name: clutter_35_s5_v6
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 5, variant 6."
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
    height: 0.107
    position: [0.413, -0.016, 0.1535]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.028, 0.035, 0.09]
    position: [0.4745, 0.025, 0.145]
    yaw: 0.588
    on: table
    mass: 0.085
    color: [0.15, 0.65, 0.3, 1]
  - name: obj02
    shape: box
    size: [0.027, 0.025, 0.095]
    position: [0.4195, 0.0575, 0.1475]
    yaw: 1.486
    on: table
    mass: 0.06
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj03
    shape: cylinder
    radius: 0.018
    height: 0.097
    position: [0.3575, 0.0365, 0.1485]
    yaw: 2.383
    on: table
    mass: 0.08
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj04
    shape: cylinder
    radius: 0.017
    height: 0.087
    position: [0.34, -0.026, 0.1435]
    yaw: -3.002185307
    on: table
    mass: 0.105
    color: [0.45, 0.3, 0.2, 1]
  - name: obj05
    shape: box
    size: [0.027, 0.027, 0.112]
    position: [0.3735, -0.083, 0.156]
    yaw: -2.105185307
    on: table
    mass: 0.055
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj06
    shape: box
    size: [0.033, 0.026, 0.104]
    position: [0.4405, -0.088, 0.152]
    yaw: -1.207185307
    on: table
    mass: 0.105
    color: [0.55, 0.35, 0.75, 1]
  - name: obj07
    shape: box
    size: [0.035, 0.036, 0.085]
    position: [0.4875, -0.04, 0.1425]
    yaw: -0.3091853072
    on: table
    mass: 0.085
    color: [0.45, 0.3, 0.2, 1]
  - name: obj08
    shape: cylinder
    radius: 0.0175
    height: 0.072
    position: [0.5225, 0.4475, 0.136]
    yaw: 2.468
    on: table
    mass: 0.15
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj09
    shape: cylinder
    radius: 0.014
    height: 0.069
    position: [0.4815, -0.4215, 0.1345]
    yaw: -0.173
    on: table
    mass: 0.195
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.021
    height: 0.067
    position: [0.4285, 0.4425, 0.1335]
    yaw: -0.583
    on: table
    mass: 0.155
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj11
    shape: box
    size: [0.026, 0.028, 0.067]
    position: [0.438, -0.422, 0.1335]
    yaw: 1.492
    on: table
    mass: 0.115
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj12
    shape: cylinder
    radius: 0.018
    height: 0.076
    position: [0.4845, 0.421, 0.138]
    yaw: 2.137
    on: table
    mass: 0.085
    color: [0.55, 0.35, 0.75, 1]
  - name: obj13
    shape: box
    size: [0.028, 0.042, 0.066]
    position: [0.515, -0.453, 0.133]
    yaw: 2.019
    on: table
    mass: 0.13
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj14
    shape: cylinder
    radius: 0.015
    height: 0.064
    position: [0.343, -0.31, 0.132]
    yaw: -2.554
    on: table
    mass: 0.08
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj15
    shape: cylinder
    radius: 0.0155
    height: 0.116
    position: [0.49, -0.2545, 0.158]
    yaw: -3.102
    on: table
    mass: 0.115
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj16
    shape: cylinder
    radius: 0.013
    height: 0.069
    position: [0.2675, 0.2425, 0.1345]
    yaw: -1.651
    on: table
    mass: 0.19
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj17
    shape: box
    size: [0.027, 0.04, 0.116]
    position: [0.433, -0.328, 0.158]
    yaw: 1.107
    on: table
    mass: 0.155
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj18
    shape: cylinder
    radius: 0.015
    height: 0.102
    position: [0.27, -0.31, 0.151]
    yaw: 2.934
    on: table
    mass: 0.185
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj19
    shape: box
    size: [0.037, 0.029, 0.102]
    position: [0.341, 0.242, 0.151]
    yaw: 1.617
    on: table
    mass: 0.13
    color: [0.9, 0.55, 0.2, 1]
  - name: obj20
    shape: cylinder
    radius: 0.018
    height: 0.09
    position: [0.4275, -0.141, 0.145]
    yaw: -2.459
    on: table
    mass: 0.115
    color: [0.45, 0.3, 0.2, 1]
  - name: obj21
    shape: box
    size: [0.036, 0.029, 0.076]
    position: [0.3955, -0.272, 0.138]
    yaw: -2.264
    on: table
    mass: 0.18
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj22
    shape: cylinder
    radius: 0.018
    height: 0.082
    position: [0.455, 0.1685, 0.141]
    yaw: 2.092
    on: table
    mass: 0.095
    color: [0.2, 0.45, 0.85, 1]
  - name: obj23
    shape: box
    size: [0.038, 0.036, 0.093]
    position: [0.3895, 0.312, 0.1465]
    yaw: -1.519
    on: table
    mass: 0.19
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj24
    shape: box
    size: [0.033, 0.028, 0.092]
    position: [0.496, 0.12, 0.146]
    yaw: -0.063
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
  - name: obj25
    shape: box
    size: [0.03, 0.031, 0.097]
    position: [0.2545, 0.3415, 0.1485]
    yaw: 2.926
    on: table
    mass: 0.11
    color: [0.2, 0.45, 0.85, 1]
  - name: obj26
    shape: cylinder
    radius: 0.013
    height: 0.086
    position: [0.3445, 0.1385, 0.143]
    yaw: 2.811
    on: table
    mass: 0.055
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj27
    shape: box
    size: [0.033, 0.041, 0.081]
    position: [0.458, 0.3305, 0.1405]
    yaw: -2.94
    on: table
    mass: 0.1
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj28
    shape: box
    size: [0.031, 0.033, 0.102]
    position: [0.447, 0.243, 0.151]
    yaw: 3.008
    on: table
    mass: 0.165
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj29
    shape: box
    size: [0.038, 0.035, 0.087]
    position: [0.492, 0.2245, 0.1435]
    yaw: -1.615
    on: table
    mass: 0.08
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj30
    shape: cylinder
    radius: 0.014
    height: 0.086
    position: [0.469, -0.1345, 0.143]
    yaw: -1.808
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj31
    shape: cylinder
    radius: 0.016
    height: 0.108
    position: [0.4315, -0.21, 0.154]
    yaw: -2.639
    on: table
    mass: 0.16
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj32
    shape: box
    size: [0.027, 0.033, 0.084]
    position: [0.403, 0.164, 0.142]
    yaw: -2.249
    on: table
    mass: 0.14
    color: [0.45, 0.3, 0.2, 1]
  - name: obj33
    shape: box
    size: [0.032, 0.028, 0.067]
    position: [0.292, 0.3, 0.1335]
    yaw: 0.704
    on: table
    mass: 0.165
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj34
    shape: box
    size: [0.03, 0.041, 0.074]
    position: [0.433, 0.1055, 0.137]
    yaw: 0.929
    on: table
    mass: 0.16
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj35
    shape: box
    size: [0.031, 0.032, 0.117]
    position: [0.4785, 0.073, 0.1585]
    yaw: 1.521
    on: table
    mass: 0.115
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
goal:
  - (holding ?arm red)
