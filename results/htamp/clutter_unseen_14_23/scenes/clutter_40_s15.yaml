name: clutter_40_s15_v10
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 40 objects, side grasps only; seed 15, variant 10."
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
    height: 0.098
    position: [0.409, 0.009, 0.149]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0135
    height: 0.119
    position: [0.48, 0.037, 0.1595]
    yaw: 0.374
    on: table
    mass: 0.12
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj02
    shape: box
    size: [0.035, 0.03, 0.109]
    position: [0.4325, 0.0855, 0.1545]
    yaw: 1.272
    on: table
    mass: 0.1
    color: [0.15, 0.65, 0.3, 1]
  - name: obj03
    shape: box
    size: [0.035, 0.034, 0.119]
    position: [0.363, 0.076, 0.1595]
    yaw: 2.169
    on: table
    mass: 0.2
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj04
    shape: cylinder
    radius: 0.013
    height: 0.109
    position: [0.3395, 0.014, 0.1545]
    yaw: 3.067
    on: table
    mass: 0.175
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj05
    shape: cylinder
    radius: 0.016
    height: 0.095
    position: [0.3545, -0.0495, 0.1475]
    yaw: -2.319185307
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj06
    shape: box
    size: [0.033, 0.033, 0.092]
    position: [0.4205, -0.0665, 0.146]
    yaw: -1.421185307
    on: table
    mass: 0.12
    color: [0.9, 0.55, 0.2, 1]
  - name: obj07
    shape: box
    size: [0.028, 0.035, 0.117]
    position: [0.473, -0.028, 0.1585]
    yaw: -0.5231853072
    on: table
    mass: 0.055
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj08
    shape: box
    size: [0.04, 0.031, 0.076]
    position: [0.4495, 0.4385, 0.138]
    yaw: 2.035
    on: table
    mass: 0.1
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj09
    shape: cylinder
    radius: 0.02
    height: 0.072
    position: [0.4775, -0.42, 0.136]
    yaw: -1.568
    on: table
    mass: 0.105
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj10
    shape: box
    size: [0.032, 0.028, 0.072]
    position: [0.496, 0.441, 0.136]
    yaw: -0.906
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj11
    shape: cylinder
    radius: 0.013
    height: 0.06
    position: [0.521, -0.455, 0.13]
    yaw: 0.276
    on: table
    mass: 0.08
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj12
    shape: cylinder
    radius: 0.0145
    height: 0.078
    position: [0.4165, 0.4135, 0.139]
    yaw: -2.023
    on: table
    mass: 0.075
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj13
    shape: cylinder
    radius: 0.0185
    height: 0.06
    position: [0.426, -0.416, 0.13]
    yaw: -1.954
    on: table
    mass: 0.14
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj14
    shape: cylinder
    radius: 0.0155
    height: 0.075
    position: [0.4815, -0.0955, 0.1375]
    yaw: 1.665
    on: table
    mass: 0.12
    color: [0.2, 0.45, 0.85, 1]
  - name: obj15
    shape: cylinder
    radius: 0.0155
    height: 0.066
    position: [0.328, 0.2585, 0.133]
    yaw: 0.703
    on: table
    mass: 0.18
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj16
    shape: cylinder
    radius: 0.0195
    height: 0.085
    position: [0.4795, 0.119, 0.1425]
    yaw: -1.201
    on: table
    mass: 0.18
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj17
    shape: box
    size: [0.034, 0.031, 0.063]
    position: [0.307, -0.2425, 0.1315]
    yaw: -0.7
    on: table
    mass: 0.09
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj18
    shape: box
    size: [0.027, 0.041, 0.116]
    position: [0.4205, 0.1785, 0.158]
    yaw: -1.031
    on: table
    mass: 0.11
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj19
    shape: box
    size: [0.039, 0.033, 0.112]
    position: [0.278, -0.3365, 0.156]
    yaw: 1.49
    on: table
    mass: 0.135
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj20
    shape: box
    size: [0.028, 0.031, 0.102]
    position: [0.4765, -0.1425, 0.151]
    yaw: 2.223
    on: table
    mass: 0.1
    color: [0.45, 0.3, 0.2, 1]
  - name: obj21
    shape: cylinder
    radius: 0.018
    height: 0.092
    position: [0.2905, 0.331, 0.146]
    yaw: 2.23
    on: table
    mass: 0.06
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj22
    shape: box
    size: [0.035, 0.03, 0.096]
    position: [0.4995, 0.278, 0.148]
    yaw: -1.869
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj23
    shape: box
    size: [0.039, 0.028, 0.078]
    position: [0.4775, 0.327, 0.139]
    yaw: -0.933
    on: table
    mass: 0.16
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj24
    shape: cylinder
    radius: 0.016
    height: 0.063
    position: [0.236, 0.308, 0.1315]
    yaw: 0.922
    on: table
    mass: 0.16
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj25
    shape: cylinder
    radius: 0.015
    height: 0.11
    position: [0.37, -0.171, 0.155]
    yaw: 0.848
    on: table
    mass: 0.075
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj26
    shape: cylinder
    radius: 0.0145
    height: 0.092
    position: [0.492, 0.1925, 0.146]
    yaw: 0.643
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj27
    shape: box
    size: [0.03, 0.027, 0.094]
    position: [0.4115, -0.2095, 0.147]
    yaw: 1.776
    on: table
    mass: 0.13
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj28
    shape: box
    size: [0.035, 0.042, 0.102]
    position: [0.379, 0.2155, 0.151]
    yaw: -2.412
    on: table
    mass: 0.135
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj29
    shape: cylinder
    radius: 0.0135
    height: 0.097
    position: [0.4305, 0.1375, 0.1485]
    yaw: -0.713
    on: table
    mass: 0.085
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj30
    shape: cylinder
    radius: 0.0165
    height: 0.114
    position: [0.356, 0.3265, 0.157]
    yaw: 2.957
    on: table
    mass: 0.12
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj31
    shape: cylinder
    radius: 0.02
    height: 0.07
    position: [0.395, 0.271, 0.135]
    yaw: -1.764
    on: table
    mass: 0.145
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj32
    shape: box
    size: [0.039, 0.029, 0.091]
    position: [0.403, -0.2845, 0.1455]
    yaw: 0.493
    on: table
    mass: 0.085
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj33
    shape: cylinder
    radius: 0.0165
    height: 0.101
    position: [0.2515, 0.1115, 0.1505]
    yaw: -1.134
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
  - name: obj34
    shape: cylinder
    radius: 0.015
    height: 0.087
    position: [0.499, -0.1775, 0.1435]
    yaw: -2.349
    on: table
    mass: 0.1
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj35
    shape: box
    size: [0.026, 0.041, 0.088]
    position: [0.493, -0.3155, 0.144]
    yaw: -2.579
    on: table
    mass: 0.08
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj36
    shape: cylinder
    radius: 0.016
    height: 0.099
    position: [0.3895, -0.127, 0.1495]
    yaw: -2.63
    on: table
    mass: 0.16
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj37
    shape: box
    size: [0.041, 0.033, 0.072]
    position: [0.45, 0.2515, 0.136]
    yaw: 1.614
    on: table
    mass: 0.095
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj38
    shape: box
    size: [0.027, 0.029, 0.076]
    position: [0.3975, 0.339, 0.138]
    yaw: -1.339
    on: table
    mass: 0.145
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj39
    shape: cylinder
    radius: 0.014
    height: 0.087
    position: [0.363, -0.219, 0.1435]
    yaw: -2.418
    on: table
    mass: 0.165
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj40
    shape: cylinder
    radius: 0.013
    height: 0.063
    position: [0.444, -0.1805, 0.1315]
    yaw: 2.264
    on: table
    mass: 0.085
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
goal:
  - (holding ?arm red)
