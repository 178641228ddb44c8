name: clutter_35_s1_v11
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 1, variant 11."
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
    height: 0.102
    position: [0.408, -0.022, 0.151]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.014
    height: 0.088
    position: [0.4705, -0.0005, 0.144]
    yaw: 0.328
    on: table
    mass: 0.195
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj02
    shape: cylinder
    radius: 0.017
    height: 0.104
    position: [0.431, 0.0425, 0.152]
    yaw: 1.226
    on: table
    mass: 0.085
    color: [0.55, 0.35, 0.75, 1]
  - name: obj03
    shape: box
    size: [0.034, 0.027, 0.091]
    position: [0.3685, 0.042, 0.1455]
    yaw: 2.124
    on: table
    mass: 0.065
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj04
    shape: cylinder
    radius: 0.0155
    height: 0.106
    position: [0.3385, -0.0135, 0.153]
    yaw: 3.021
    on: table
    mass: 0.175
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj05
    shape: box
    size: [0.03, 0.029, 0.11]
    position: [0.3605, -0.0685, 0.155]
    yaw: -2.364185307
    on: table
    mass: 0.19
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj06
    shape: box
    size: [0.032, 0.028, 0.103]
    position: [0.4155, -0.0925, 0.1515]
    yaw: -1.467185307
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj07
    shape: box
    size: [0.025, 0.033, 0.113]
    position: [0.4675, -0.06, 0.1565]
    yaw: -0.5691853072
    on: table
    mass: 0.05
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj08
    shape: box
    size: [0.028, 0.027, 0.065]
    position: [0.4725, 0.426, 0.1325]
    yaw: 0.755
    on: table
    mass: 0.13
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj09
    shape: box
    size: [0.039, 0.026, 0.065]
    position: [0.512, -0.433, 0.1325]
    yaw: -2.773
    on: table
    mass: 0.11
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj10
    shape: cylinder
    radius: 0.0205
    height: 0.061
    position: [0.5175, 0.4425, 0.1305]
    yaw: -2.487
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj11
    shape: box
    size: [0.029, 0.025, 0.066]
    position: [0.4305, -0.4145, 0.133]
    yaw: -0.66
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj12
    shape: cylinder
    radius: 0.0175
    height: 0.075
    position: [0.4245, 0.4185, 0.1375]
    yaw: -0.04
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj13
    shape: cylinder
    radius: 0.0145
    height: 0.079
    position: [0.4615, -0.4455, 0.1395]
    yaw: -0.968
    on: table
    mass: 0.16
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj14
    shape: box
    size: [0.036, 0.037, 0.067]
    position: [0.414, 0.168, 0.1335]
    yaw: -2.879
    on: table
    mass: 0.09
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj15
    shape: box
    size: [0.034, 0.029, 0.074]
    position: [0.392, -0.2755, 0.137]
    yaw: -0.021
    on: table
    mass: 0.065
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj16
    shape: cylinder
    radius: 0.017
    height: 0.12
    position: [0.4755, 0.274, 0.16]
    yaw: -2.604
    on: table
    mass: 0.09
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj17
    shape: cylinder
    radius: 0.0195
    height: 0.112
    position: [0.4605, -0.249, 0.156]
    yaw: 1.768
    on: table
    mass: 0.2
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj18
    shape: cylinder
    radius: 0.017
    height: 0.069
    position: [0.343, -0.313, 0.1345]
    yaw: -1.113
    on: table
    mass: 0.185
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj19
    shape: box
    size: [0.027, 0.035, 0.098]
    position: [0.48, 0.149, 0.149]
    yaw: 1.299
    on: table
    mass: 0.12
    color: [0.2, 0.45, 0.85, 1]
  - name: obj20
    shape: box
    size: [0.028, 0.036, 0.089]
    position: [0.46, 0.3265, 0.1445]
    yaw: -2.643
    on: table
    mass: 0.08
    color: [0.6, 0.6, 0.6, 1]
    features: [light]
  - name: obj21
    shape: cylinder
    radius: 0.0185
    height: 0.064
    position: [0.4285, -0.1545, 0.132]
    yaw: -2.009
    on: table
    mass: 0.115
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj22
    shape: cylinder
    radius: 0.0155
    height: 0.116
    position: [0.389, 0.3035, 0.158]
    yaw: 2.652
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj23
    shape: cylinder
    radius: 0.019
    height: 0.061
    position: [0.5005, 0.2165, 0.1305]
    yaw: -3.043
    on: table
    mass: 0.175
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj24
    shape: cylinder
    radius: 0.02
    height: 0.1
    position: [0.3005, -0.2285, 0.15]
    yaw: 1.14
    on: table
    mass: 0.155
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj25
    shape: cylinder
    radius: 0.0155
    height: 0.1
    position: [0.3495, -0.2425, 0.15]
    yaw: -0.386
    on: table
    mass: 0.14
    color: [0.2, 0.7, 0.75, 1]
  - name: obj26
    shape: box
    size: [0.032, 0.031, 0.082]
    position: [0.2845, -0.3375, 0.141]
    yaw: -0.602
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
  - name: obj27
    shape: box
    size: [0.037, 0.042, 0.104]
    position: [0.4095, -0.2145, 0.152]
    yaw: -1.169
    on: table
    mass: 0.07
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj28
    shape: cylinder
    radius: 0.014
    height: 0.06
    position: [0.4175, -0.341, 0.13]
    yaw: 0.392
    on: table
    mass: 0.11
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj29
    shape: cylinder
    radius: 0.0195
    height: 0.089
    position: [0.4805, 0.092, 0.1445]
    yaw: -2.029
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj30
    shape: box
    size: [0.038, 0.028, 0.113]
    position: [0.285, 0.297, 0.1565]
    yaw: -1.902
    on: table
    mass: 0.11
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj31
    shape: cylinder
    radius: 0.013
    height: 0.114
    position: [0.3295, -0.1945, 0.157]
    yaw: -2.4
    on: table
    mass: 0.155
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj32
    shape: box
    size: [0.026, 0.028, 0.1]
    position: [0.3765, 0.241, 0.15]
    yaw: -0.372
    on: table
    mass: 0.055
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj33
    shape: box
    size: [0.035, 0.042, 0.114]
    position: [0.2435, 0.3205, 0.157]
    yaw: 2.868
    on: table
    mass: 0.115
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj34
    shape: box
    size: [0.036, 0.036, 0.106]
    position: [0.4885, -0.1445, 0.153]
    yaw: 2.107
    on: table
    mass: 0.08
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj35
    shape: cylinder
    radius: 0.0195
    height: 0.099
    position: [0.377, -0.16, 0.1495]
    yaw: -1.777
    on: table
    mass: 0.185
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
