name: clutter_35_s7_v18
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 7, variant 18."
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
    position: [0.397, 0.008, 0.1545]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0155
    height: 0.103
    position: [0.4685, 0.0245, 0.1515]
    yaw: 0.229
    on: table
    mass: 0.095
    color: [0.15, 0.65, 0.3, 1]
  - name: obj02
    shape: box
    size: [0.031, 0.032, 0.101]
    position: [0.4295, 0.0765, 0.1505]
    yaw: 1.127
    on: table
    mass: 0.1
    color: [0.45, 0.3, 0.2, 1]
  - name: obj03
    shape: cylinder
    radius: 0.015
    height: 0.088
    position: [0.3675, 0.0685, 0.144]
    yaw: 2.024
    on: table
    mass: 0.15
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj04
    shape: cylinder
    radius: 0.0145
    height: 0.094
    position: [0.328, 0.0235, 0.147]
    yaw: 2.922
    on: table
    mass: 0.195
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj05
    shape: box
    size: [0.029, 0.034, 0.109]
    position: [0.34, -0.038, 0.1545]
    yaw: -2.463185307
    on: table
    mass: 0.19
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj06
    shape: box
    size: [0.034, 0.03, 0.103]
    position: [0.3975, -0.0625, 0.1515]
    yaw: -1.566185307
    on: table
    mass: 0.09
    color: [0.45, 0.3, 0.2, 1]
  - name: obj07
    shape: box
    size: [0.028, 0.034, 0.115]
    position: [0.4525, -0.036, 0.1575]
    yaw: -0.6681853072
    on: table
    mass: 0.08
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj08
    shape: cylinder
    radius: 0.015
    height: 0.069
    position: [0.422, 0.416, 0.1345]
    yaw: -2.65
    on: table
    mass: 0.13
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj09
    shape: cylinder
    radius: 0.021
    height: 0.07
    position: [0.5075, -0.421, 0.135]
    yaw: 1.723
    on: table
    mass: 0.17
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj10
    shape: box
    size: [0.033, 0.036, 0.08]
    position: [0.4805, 0.4325, 0.14]
    yaw: 2.085
    on: table
    mass: 0.065
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj11
    shape: cylinder
    radius: 0.0135
    height: 0.076
    position: [0.427, -0.413, 0.138]
    yaw: -3.001
    on: table
    mass: 0.09
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj12
    shape: cylinder
    radius: 0.013
    height: 0.071
    position: [0.5265, 0.4155, 0.1355]
    yaw: 1.353
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj13
    shape: box
    size: [0.04, 0.037, 0.07]
    position: [0.4585, -0.453, 0.135]
    yaw: -3.095
    on: table
    mass: 0.195
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj14
    shape: cylinder
    radius: 0.0195
    height: 0.094
    position: [0.4585, 0.1995, 0.147]
    yaw: -2.268
    on: table
    mass: 0.125
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj15
    shape: cylinder
    radius: 0.014
    height: 0.08
    position: [0.2855, 0.3245, 0.14]
    yaw: -1.846
    on: table
    mass: 0.08
    color: [0.9, 0.55, 0.2, 1]
    features: [small, light]
  - name: obj16
    shape: box
    size: [0.032, 0.039, 0.099]
    position: [0.3845, 0.2775, 0.1495]
    yaw: 1.898
    on: table
    mass: 0.16
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj17
    shape: cylinder
    radius: 0.02
    height: 0.115
    position: [0.3615, -0.3105, 0.1575]
    yaw: 0.67
    on: table
    mass: 0.085
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj18
    shape: box
    size: [0.037, 0.04, 0.12]
    position: [0.472, 0.264, 0.16]
    yaw: 1.282
    on: table
    mass: 0.145
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj19
    shape: cylinder
    radius: 0.019
    height: 0.09
    position: [0.251, -0.285, 0.145]
    yaw: 1.37
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj20
    shape: box
    size: [0.027, 0.026, 0.075]
    position: [0.464, -0.331, 0.1375]
    yaw: -0.428
    on: table
    mass: 0.12
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj21
    shape: box
    size: [0.037, 0.026, 0.088]
    position: [0.496, -0.0625, 0.144]
    yaw: 1.616
    on: table
    mass: 0.07
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj22
    shape: cylinder
    radius: 0.013
    height: 0.092
    position: [0.415, -0.1405, 0.146]
    yaw: -0.922
    on: table
    mass: 0.155
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj23
    shape: cylinder
    radius: 0.018
    height: 0.101
    position: [0.375, -0.1275, 0.1505]
    yaw: -0.863
    on: table
    mass: 0.07
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj24
    shape: box
    size: [0.027, 0.038, 0.106]
    position: [0.2695, -0.335, 0.153]
    yaw: 0.732
    on: table
    mass: 0.08
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj25
    shape: box
    size: [0.026, 0.028, 0.115]
    position: [0.356, -0.259, 0.1575]
    yaw: 0.492
    on: table
    mass: 0.1
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj26
    shape: cylinder
    radius: 0.016
    height: 0.076
    position: [0.404, 0.1775, 0.138]
    yaw: 1.72
    on: table
    mass: 0.185
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj27
    shape: cylinder
    radius: 0.016
    height: 0.107
    position: [0.4205, 0.3355, 0.1535]
    yaw: 2.538
    on: table
    mass: 0.175
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj28
    shape: cylinder
    radius: 0.0185
    height: 0.062
    position: [0.5, 0.175, 0.131]
    yaw: 1.52
    on: table
    mass: 0.135
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj29
    shape: cylinder
    radius: 0.018
    height: 0.066
    position: [0.4735, -0.1715, 0.133]
    yaw: 2.448
    on: table
    mass: 0.19
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj30
    shape: cylinder
    radius: 0.0135
    height: 0.108
    position: [0.465, -0.288, 0.154]
    yaw: 1.632
    on: table
    mass: 0.135
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj31
    shape: cylinder
    radius: 0.0185
    height: 0.104
    position: [0.4205, -0.1895, 0.152]
    yaw: 2.852
    on: table
    mass: 0.175
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj32
    shape: cylinder
    radius: 0.016
    height: 0.108
    position: [0.489, -0.126, 0.154]
    yaw: 1.641
    on: table
    mass: 0.075
    color: [0.2, 0.45, 0.85, 1]
    features: [light]
  - name: obj33
    shape: cylinder
    radius: 0.014
    height: 0.115
    position: [0.4155, -0.294, 0.1575]
    yaw: -1.04
    on: table
    mass: 0.175
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj34
    shape: cylinder
    radius: 0.02
    height: 0.094
    position: [0.4425, -0.234, 0.147]
    yaw: -0.154
    on: table
    mass: 0.08
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj35
    shape: box
    size: [0.027, 0.034, 0.107]
    position: [0.4815, 0.095, 0.1535]
    yaw: 2.287
    on: table
    mass: 0.08
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
goal:
  - (holding ?arm red)
