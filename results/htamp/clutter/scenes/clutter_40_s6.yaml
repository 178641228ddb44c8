name: clutter_40_s6_v7
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 40 objects, side grasps only; seed 6, variant 7."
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
    height: 0.103
    position: [0.387, -0.002, 0.1515]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0155
    height: 0.111
    position: [0.449, 0.0355, 0.1555]
    yaw: 0.542
    on: table
    mass: 0.06
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj02
    shape: cylinder
    radius: 0.0165
    height: 0.095
    position: [0.3965, 0.072, 0.1475]
    yaw: 1.44
    on: table
    mass: 0.155
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj03
    shape: box
    size: [0.028, 0.025, 0.117]
    position: [0.3365, 0.0505, 0.1585]
    yaw: 2.338
    on: table
    mass: 0.135
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj04
    shape: box
    size: [0.026, 0.03, 0.119]
    position: [0.3155, -0.0085, 0.1595]
    yaw: -3.048185307
    on: table
    mass: 0.155
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj05
    shape: box
    size: [0.033, 0.034, 0.113]
    position: [0.344, -0.0675, 0.1565]
    yaw: -2.150185307
    on: table
    mass: 0.11
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj06
    shape: box
    size: [0.026, 0.036, 0.1]
    position: [0.4095, -0.07, 0.15]
    yaw: -1.253185307
    on: table
    mass: 0.08
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj07
    shape: box
    size: [0.027, 0.033, 0.107]
    position: [0.4545, -0.027, 0.1535]
    yaw: -0.3551853072
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
  - name: obj08
    shape: cylinder
    radius: 0.015
    height: 0.077
    position: [0.4445, 0.4105, 0.1385]
    yaw: 0.093
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj09
    shape: box
    size: [0.041, 0.03, 0.072]
    position: [0.4315, -0.4315, 0.136]
    yaw: 0.969
    on: table
    mass: 0.07
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj10
    shape: cylinder
    radius: 0.016
    height: 0.071
    position: [0.4905, 0.4535, 0.1355]
    yaw: 2.163
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj11
    shape: box
    size: [0.034, 0.039, 0.075]
    position: [0.491, -0.4485, 0.1375]
    yaw: -0.666
    on: table
    mass: 0.19
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj12
    shape: cylinder
    radius: 0.015
    height: 0.068
    position: [0.5225, 0.412, 0.134]
    yaw: 2.783
    on: table
    mass: 0.1
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj13
    shape: cylinder
    radius: 0.0145
    height: 0.08
    position: [0.514, -0.41, 0.14]
    yaw: -2.947
    on: table
    mass: 0.105
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj14
    shape: box
    size: [0.026, 0.039, 0.063]
    position: [0.4515, 0.209, 0.1315]
    yaw: -0.711
    on: table
    mass: 0.115
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj15
    shape: cylinder
    radius: 0.02
    height: 0.074
    position: [0.2935, 0.2315, 0.137]
    yaw: -1.661
    on: table
    mass: 0.085
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj16
    shape: cylinder
    radius: 0.017
    height: 0.075
    position: [0.487, 0.0745, 0.1375]
    yaw: 2.681
    on: table
    mass: 0.1
    color: [0.15, 0.65, 0.3, 1]
  - name: obj17
    shape: box
    size: [0.034, 0.026, 0.112]
    position: [0.4625, 0.303, 0.156]
    yaw: -1.12
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj18
    shape: box
    size: [0.028, 0.027, 0.06]
    position: [0.438, 0.1495, 0.13]
    yaw: 0.295
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj19
    shape: box
    size: [0.037, 0.029, 0.106]
    position: [0.359, 0.209, 0.153]
    yaw: -3.011
    on: table
    mass: 0.145
    color: [0.15, 0.65, 0.3, 1]
  - name: obj20
    shape: box
    size: [0.039, 0.033, 0.066]
    position: [0.42, -0.2205, 0.133]
    yaw: 2.251
    on: table
    mass: 0.105
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj21
    shape: box
    size: [0.036, 0.036, 0.085]
    position: [0.3435, 0.1595, 0.1425]
    yaw: -1.756
    on: table
    mass: 0.165
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj22
    shape: box
    size: [0.032, 0.041, 0.086]
    position: [0.4885, -0.1595, 0.143]
    yaw: -2.364
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj23
    shape: box
    size: [0.032, 0.029, 0.092]
    position: [0.3095, 0.2935, 0.146]
    yaw: -0.135
    on: table
    mass: 0.105
    color: [0.2, 0.45, 0.85, 1]
  - name: obj24
    shape: box
    size: [0.03, 0.038, 0.119]
    position: [0.3555, -0.269, 0.1595]
    yaw: 0.878
    on: table
    mass: 0.12
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj25
    shape: box
    size: [0.027, 0.026, 0.086]
    position: [0.413, -0.1575, 0.143]
    yaw: -1.107
    on: table
    mass: 0.195
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj26
    shape: cylinder
    radius: 0.0195
    height: 0.085
    position: [0.313, -0.2995, 0.1425]
    yaw: 1.845
    on: table
    mass: 0.19
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj27
    shape: cylinder
    radius: 0.0175
    height: 0.073
    position: [0.364, -0.337, 0.1365]
    yaw: 1.244
    on: table
    mass: 0.175
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj28
    shape: cylinder
    radius: 0.013
    height: 0.076
    position: [0.4095, 0.3345, 0.138]
    yaw: -1.24
    on: table
    mass: 0.075
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj29
    shape: cylinder
    radius: 0.0195
    height: 0.065
    position: [0.417, -0.305, 0.1325]
    yaw: 2.319
    on: table
    mass: 0.17
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj30
    shape: box
    size: [0.04, 0.027, 0.064]
    position: [0.487, -0.332, 0.132]
    yaw: 2.536
    on: table
    mass: 0.08
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj31
    shape: box
    size: [0.039, 0.033, 0.079]
    position: [0.462, -0.1, 0.1395]
    yaw: 0.626
    on: table
    mass: 0.18
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj32
    shape: cylinder
    radius: 0.018
    height: 0.098
    position: [0.2425, 0.2845, 0.149]
    yaw: 1.165
    on: table
    mass: 0.145
    color: [0.9, 0.55, 0.2, 1]
  - name: obj33
    shape: box
    size: [0.041, 0.036, 0.072]
    position: [0.367, 0.2645, 0.136]
    yaw: -0.839
    on: table
    mass: 0.085
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj34
    shape: cylinder
    radius: 0.0185
    height: 0.084
    position: [0.2715, 0.329, 0.142]
    yaw: -0.095
    on: table
    mass: 0.165
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj35
    shape: box
    size: [0.025, 0.041, 0.095]
    position: [0.5, 0.3135, 0.1475]
    yaw: 0.254
    on: table
    mass: 0.13
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj36
    shape: box
    size: [0.029, 0.041, 0.093]
    position: [0.3615, 0.33, 0.1465]
    yaw: 2.905
    on: table
    mass: 0.15
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj37
    shape: cylinder
    radius: 0.017
    height: 0.091
    position: [0.2465, -0.2925, 0.1455]
    yaw: 0.716
    on: table
    mass: 0.13
    color: [0.15, 0.65, 0.3, 1]
  - name: obj38
    shape: cylinder
    radius: 0.02
    height: 0.084
    position: [0.4985, -0.2845, 0.142]
    yaw: -2.633
    on: table
    mass: 0.09
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj39
    shape: box
    size: [0.031, 0.026, 0.093]
    position: [0.3505, -0.2, 0.1465]
    yaw: 0.692
    on: table
    mass: 0.11
    color: [0.15, 0.65, 0.3, 1]
  - name: obj40
    shape: cylinder
    radius: 0.0175
    height: 0.114
    position: [0.4895, -0.216, 0.157]
    yaw: -1.205
    on: table
    mass: 0.165
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
