name: clutter_30_s18_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 18, variant 1."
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
    height: 0.106
    position: [0.388, 0.025, 0.153]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0145
    height: 0.111
    position: [0.4585, 0.049, 0.1555]
    yaw: 0.331
    on: table
    mass: 0.12
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj02
    shape: cylinder
    radius: 0.0175
    height: 0.113
    position: [0.412, 0.0925, 0.1565]
    yaw: 1.229
    on: table
    mass: 0.12
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj03
    shape: cylinder
    radius: 0.0175
    height: 0.102
    position: [0.348, 0.0895, 0.151]
    yaw: 2.127
    on: table
    mass: 0.2
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj04
    shape: cylinder
    radius: 0.0155
    height: 0.087
    position: [0.318, 0.0335, 0.1435]
    yaw: 3.024
    on: table
    mass: 0.14
    color: [0.6, 0.6, 0.6, 1]
  - name: obj05
    shape: box
    size: [0.031, 0.033, 0.089]
    position: [0.333, -0.0295, 0.1445]
    yaw: -2.361185307
    on: table
    mass: 0.085
    color: [0.2, 0.7, 0.75, 1]
  - name: obj06
    shape: box
    size: [0.034, 0.033, 0.085]
    position: [0.396, -0.0505, 0.1425]
    yaw: -1.464185307
    on: table
    mass: 0.095
    color: [0.2, 0.45, 0.85, 1]
  - name: obj07
    shape: box
    size: [0.033, 0.035, 0.094]
    position: [0.4525, -0.016, 0.147]
    yaw: -0.5661853072
    on: table
    mass: 0.145
    color: [0.6, 0.6, 0.6, 1]
  - name: obj08
    shape: cylinder
    radius: 0.017
    height: 0.077
    position: [0.4915, 0.437, 0.1385]
    yaw: 0.741
    on: table
    mass: 0.13
    color: [0.45, 0.3, 0.2, 1]
  - name: obj09
    shape: cylinder
    radius: 0.0145
    height: 0.072
    position: [0.426, -0.439, 0.136]
    yaw: 2.563
    on: table
    mass: 0.175
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.013
    height: 0.067
    position: [0.4435, 0.4105, 0.1335]
    yaw: 1.936
    on: table
    mass: 0.14
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj11
    shape: cylinder
    radius: 0.013
    height: 0.063
    position: [0.5215, -0.4295, 0.1315]
    yaw: 2.289
    on: table
    mass: 0.12
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj12
    shape: cylinder
    radius: 0.02
    height: 0.078
    position: [0.447, 0.4545, 0.139]
    yaw: -2.478
    on: table
    mass: 0.17
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj13
    shape: cylinder
    radius: 0.013
    height: 0.071
    position: [0.48, -0.4095, 0.1355]
    yaw: -2.649
    on: table
    mass: 0.07
    color: [0.9, 0.55, 0.2, 1]
    features: [small, light]
  - name: obj14
    shape: box
    size: [0.03, 0.041, 0.07]
    position: [0.3595, -0.2945, 0.135]
    yaw: -2.098
    on: table
    mass: 0.125
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj15
    shape: box
    size: [0.026, 0.041, 0.064]
    position: [0.372, 0.251, 0.132]
    yaw: -2.145
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj16
    shape: box
    size: [0.027, 0.029, 0.111]
    position: [0.4405, -0.2215, 0.1555]
    yaw: -0.414
    on: table
    mass: 0.065
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj17
    shape: box
    size: [0.034, 0.026, 0.106]
    position: [0.4775, 0.1545, 0.153]
    yaw: -1.039
    on: table
    mass: 0.05
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj18
    shape: box
    size: [0.04, 0.041, 0.096]
    position: [0.3845, -0.1945, 0.148]
    yaw: 0.075
    on: table
    mass: 0.1
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj19
    shape: cylinder
    radius: 0.015
    height: 0.092
    position: [0.326, 0.2955, 0.146]
    yaw: -0.572
    on: table
    mass: 0.055
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj20
    shape: box
    size: [0.029, 0.041, 0.09]
    position: [0.323, -0.146, 0.145]
    yaw: 1.993
    on: table
    mass: 0.115
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj21
    shape: box
    size: [0.034, 0.034, 0.084]
    position: [0.414, -0.2605, 0.142]
    yaw: -0.577
    on: table
    mass: 0.14
    color: [0.15, 0.65, 0.3, 1]
  - name: obj22
    shape: cylinder
    radius: 0.0195
    height: 0.084
    position: [0.425, -0.1335, 0.142]
    yaw: -1.887
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj23
    shape: cylinder
    radius: 0.0125
    height: 0.118
    position: [0.45, 0.3415, 0.159]
    yaw: -1.717
    on: table
    mass: 0.12
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj24
    shape: cylinder
    radius: 0.0205
    height: 0.093
    position: [0.467, -0.168, 0.1465]
    yaw: 1.602
    on: table
    mass: 0.2
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj25
    shape: cylinder
    radius: 0.0165
    height: 0.066
    position: [0.4225, 0.2115, 0.133]
    yaw: -0.962
    on: table
    mass: 0.185
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj26
    shape: cylinder
    radius: 0.0145
    height: 0.105
    position: [0.322, -0.2515, 0.1525]
    yaw: 1.344
    on: table
    mass: 0.07
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj27
    shape: cylinder
    radius: 0.019
    height: 0.112
    position: [0.2905, -0.3315, 0.156]
    yaw: -0.683
    on: table
    mass: 0.095
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj28
    shape: cylinder
    radius: 0.013
    height: 0.107
    position: [0.4755, -0.2615, 0.1535]
    yaw: -1.921
    on: table
    mass: 0.125
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj29
    shape: cylinder
    radius: 0.0125
    height: 0.107
    position: [0.5035, -0.236, 0.1535]
    yaw: -1.15
    on: table
    mass: 0.195
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj30
    shape: cylinder
    radius: 0.017
    height: 0.079
    position: [0.3315, -0.2085, 0.1395]
    yaw: -1.441
    on: table
    mass: 0.105
    color: [0.2, 0.45, 0.85, 1]
goal:
  - (holding ?arm red)
