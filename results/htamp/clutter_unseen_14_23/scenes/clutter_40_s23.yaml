name: clutter_40_s23_v10
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 40 objects, side grasps only; seed 23, variant 10."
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
    radius: 0.019
    height: 0.105
    position: [0.401, 0.027, 0.1525]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.03, 0.029, 0.119]
    position: [0.465, 0.067, 0.1595]
    yaw: 0.558
    on: table
    mass: 0.115
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj02
    shape: cylinder
    radius: 0.0175
    height: 0.094
    position: [0.41, 0.103, 0.147]
    yaw: 1.456
    on: table
    mass: 0.055
    color: [0.2, 0.45, 0.85, 1]
    features: [light]
  - name: obj03
    shape: box
    size: [0.028, 0.029, 0.097]
    position: [0.3525, 0.076, 0.1485]
    yaw: 2.353
    on: table
    mass: 0.19
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj04
    shape: box
    size: [0.033, 0.033, 0.112]
    position: [0.329, 0.019, 0.156]
    yaw: -3.032185307
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj05
    shape: box
    size: [0.027, 0.03, 0.111]
    position: [0.3635, -0.0325, 0.1555]
    yaw: -2.134185307
    on: table
    mass: 0.1
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj06
    shape: box
    size: [0.029, 0.026, 0.119]
    position: [0.4255, -0.0445, 0.1595]
    yaw: -1.237185307
    on: table
    mass: 0.17
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj07
    shape: box
    size: [0.032, 0.034, 0.113]
    position: [0.473, 0.0015, 0.1565]
    yaw: -0.3391853072
    on: table
    mass: 0.11
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj08
    shape: box
    size: [0.03, 0.038, 0.06]
    position: [0.475, 0.4335, 0.13]
    yaw: 0.503
    on: table
    mass: 0.15
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj09
    shape: box
    size: [0.029, 0.029, 0.075]
    position: [0.485, -0.4285, 0.1375]
    yaw: -0.823
    on: table
    mass: 0.15
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj10
    shape: box
    size: [0.026, 0.032, 0.067]
    position: [0.521, 0.4285, 0.1335]
    yaw: -3.055
    on: table
    mass: 0.175
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj11
    shape: box
    size: [0.042, 0.039, 0.079]
    position: [0.435, -0.4345, 0.1395]
    yaw: 1.882
    on: table
    mass: 0.2
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj12
    shape: box
    size: [0.041, 0.036, 0.073]
    position: [0.4255, 0.4185, 0.1365]
    yaw: 1.582
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj13
    shape: cylinder
    radius: 0.017
    height: 0.066
    position: [0.518, -0.4555, 0.133]
    yaw: 0.936
    on: table
    mass: 0.1
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj14
    shape: cylinder
    radius: 0.0165
    height: 0.092
    position: [0.419, -0.2125, 0.146]
    yaw: -2.812
    on: table
    mass: 0.11
    color: [0.2, 0.7, 0.75, 1]
  - name: obj15
    shape: box
    size: [0.026, 0.039, 0.115]
    position: [0.349, -0.292, 0.1575]
    yaw: 1.443
    on: table
    mass: 0.155
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj16
    shape: cylinder
    radius: 0.0195
    height: 0.099
    position: [0.4035, -0.1525, 0.1495]
    yaw: -0.998
    on: table
    mass: 0.08
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj17
    shape: box
    size: [0.034, 0.038, 0.079]
    position: [0.324, 0.2445, 0.1395]
    yaw: 0.817
    on: table
    mass: 0.13
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj18
    shape: cylinder
    radius: 0.0165
    height: 0.077
    position: [0.356, 0.2925, 0.1385]
    yaw: -0.788
    on: table
    mass: 0.11
    color: [0.15, 0.65, 0.3, 1]
  - name: obj19
    shape: cylinder
    radius: 0.0185
    height: 0.116
    position: [0.454, -0.1665, 0.158]
    yaw: 2.618
    on: table
    mass: 0.105
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj20
    shape: cylinder
    radius: 0.0145
    height: 0.085
    position: [0.484, 0.1295, 0.1425]
    yaw: 1.045
    on: table
    mass: 0.095
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj21
    shape: box
    size: [0.03, 0.031, 0.097]
    position: [0.2685, 0.316, 0.1485]
    yaw: 1.811
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
  - name: obj22
    shape: box
    size: [0.037, 0.025, 0.099]
    position: [0.359, 0.184, 0.1495]
    yaw: -2.939
    on: table
    mass: 0.09
    color: [0.55, 0.35, 0.75, 1]
  - name: obj23
    shape: cylinder
    radius: 0.0125
    height: 0.071
    position: [0.4955, -0.2685, 0.1355]
    yaw: 2.901
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj24
    shape: cylinder
    radius: 0.016
    height: 0.085
    position: [0.3125, 0.3285, 0.1425]
    yaw: -2.979
    on: table
    mass: 0.055
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj25
    shape: box
    size: [0.04, 0.031, 0.117]
    position: [0.469, 0.337, 0.1585]
    yaw: 0.003
    on: table
    mass: 0.17
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj26
    shape: box
    size: [0.026, 0.041, 0.095]
    position: [0.4685, 0.2195, 0.1475]
    yaw: -2.312
    on: table
    mass: 0.185
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj27
    shape: cylinder
    radius: 0.0195
    height: 0.078
    position: [0.4725, -0.2155, 0.139]
    yaw: 2.72
    on: table
    mass: 0.195
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj28
    shape: box
    size: [0.025, 0.033, 0.113]
    position: [0.4455, 0.1515, 0.1565]
    yaw: 0.866
    on: table
    mass: 0.14
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj29
    shape: box
    size: [0.042, 0.038, 0.074]
    position: [0.416, 0.259, 0.137]
    yaw: 0.304
    on: table
    mass: 0.075
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj30
    shape: cylinder
    radius: 0.0145
    height: 0.07
    position: [0.4165, 0.3445, 0.135]
    yaw: 2.146
    on: table
    mass: 0.125
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj31
    shape: cylinder
    radius: 0.013
    height: 0.102
    position: [0.4685, -0.1055, 0.151]
    yaw: 2.169
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj32
    shape: box
    size: [0.037, 0.038, 0.107]
    position: [0.2995, -0.32, 0.1535]
    yaw: -2.51
    on: table
    mass: 0.18
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj33
    shape: cylinder
    radius: 0.017
    height: 0.12
    position: [0.36, -0.335, 0.16]
    yaw: -0.344
    on: table
    mass: 0.105
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj34
    shape: box
    size: [0.029, 0.039, 0.098]
    position: [0.363, -0.228, 0.149]
    yaw: -0.029
    on: table
    mass: 0.095
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj35
    shape: cylinder
    radius: 0.0155
    height: 0.109
    position: [0.452, -0.3095, 0.1545]
    yaw: -0.157
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj36
    shape: cylinder
    radius: 0.0145
    height: 0.082
    position: [0.401, 0.3085, 0.141]
    yaw: -2.781
    on: table
    mass: 0.105
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj37
    shape: cylinder
    radius: 0.02
    height: 0.064
    position: [0.242, -0.297, 0.132]
    yaw: -2.429
    on: table
    mass: 0.09
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj38
    shape: cylinder
    radius: 0.014
    height: 0.092
    position: [0.4235, -0.2765, 0.146]
    yaw: -0.236
    on: table
    mass: 0.2
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj39
    shape: box
    size: [0.034, 0.041, 0.098]
    position: [0.413, 0.1985, 0.149]
    yaw: -0.477
    on: table
    mass: 0.06
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj40
    shape: box
    size: [0.037, 0.027, 0.083]
    position: [0.4885, -0.0615, 0.1415]
    yaw: 1.706
    on: table
    mass: 0.125
    color: [0.15, 0.65, 0.3, 1]
goal:
  - (holding ?arm red)
