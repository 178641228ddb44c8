name: clutter_35_s13_v17
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 13, variant 17."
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
    position: [0.418, -0.003, 0.1535]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.027, 0.035, 0.104]
    position: [0.4835, 0.0245, 0.152]
    yaw: 0.397
    on: table
    mass: 0.135
    color: [0.45, 0.3, 0.2, 1]
  - name: obj02
    shape: cylinder
    radius: 0.017
    height: 0.108
    position: [0.438, 0.067, 0.154]
    yaw: 1.295
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
  - name: obj03
    shape: cylinder
    radius: 0.017
    height: 0.089
    position: [0.3735, 0.059, 0.1445]
    yaw: 2.192
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
  - name: obj04
    shape: box
    size: [0.032, 0.03, 0.111]
    position: [0.345, 0.001, 0.1555]
    yaw: 3.09
    on: table
    mass: 0.06
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj05
    shape: box
    size: [0.032, 0.028, 0.098]
    position: [0.3705, -0.0565, 0.149]
    yaw: -2.296185307
    on: table
    mass: 0.195
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj06
    shape: box
    size: [0.031, 0.031, 0.117]
    position: [0.43, -0.0725, 0.1585]
    yaw: -1.398185307
    on: table
    mass: 0.075
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj07
    shape: box
    size: [0.035, 0.03, 0.105]
    position: [0.486, -0.04, 0.1525]
    yaw: -0.5011853072
    on: table
    mass: 0.065
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj08
    shape: cylinder
    radius: 0.0175
    height: 0.07
    position: [0.4775, 0.4235, 0.135]
    yaw: -0.32
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj09
    shape: box
    size: [0.036, 0.03, 0.072]
    position: [0.4425, -0.451, 0.136]
    yaw: 1.919
    on: table
    mass: 0.16
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj10
    shape: box
    size: [0.027, 0.035, 0.067]
    position: [0.4195, 0.4465, 0.1335]
    yaw: -3.013
    on: table
    mass: 0.16
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj11
    shape: box
    size: [0.032, 0.026, 0.068]
    position: [0.5075, -0.417, 0.134]
    yaw: 2.381
    on: table
    mass: 0.14
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj12
    shape: cylinder
    radius: 0.015
    height: 0.073
    position: [0.506, 0.457, 0.1365]
    yaw: -0.039
    on: table
    mass: 0.105
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj13
    shape: cylinder
    radius: 0.0135
    height: 0.077
    position: [0.498, -0.4585, 0.1385]
    yaw: 1.411
    on: table
    mass: 0.15
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj14
    shape: box
    size: [0.04, 0.033, 0.114]
    position: [0.4705, -0.1245, 0.157]
    yaw: -0.951
    on: table
    mass: 0.085
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj15
    shape: cylinder
    radius: 0.014
    height: 0.09
    position: [0.496, 0.2265, 0.145]
    yaw: 2.653
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj16
    shape: box
    size: [0.027, 0.029, 0.069]
    position: [0.466, -0.2065, 0.1345]
    yaw: -0.384
    on: table
    mass: 0.13
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj17
    shape: box
    size: [0.028, 0.041, 0.07]
    position: [0.457, 0.297, 0.135]
    yaw: -1.473
    on: table
    mass: 0.135
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj18
    shape: cylinder
    radius: 0.0205
    height: 0.066
    position: [0.444, 0.208, 0.133]
    yaw: 2.321
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj19
    shape: box
    size: [0.027, 0.028, 0.117]
    position: [0.412, 0.2475, 0.1585]
    yaw: 1.22
    on: table
    mass: 0.07
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj20
    shape: box
    size: [0.026, 0.037, 0.066]
    position: [0.2465, 0.3265, 0.133]
    yaw: -1.997
    on: table
    mass: 0.075
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj21
    shape: cylinder
    radius: 0.0195
    height: 0.119
    position: [0.4825, -0.3285, 0.1595]
    yaw: 1.473
    on: table
    mass: 0.17
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj22
    shape: box
    size: [0.038, 0.035, 0.113]
    position: [0.302, 0.2855, 0.1565]
    yaw: 0.982
    on: table
    mass: 0.065
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj23
    shape: cylinder
    radius: 0.0165
    height: 0.113
    position: [0.3045, -0.2595, 0.1565]
    yaw: -0.293
    on: table
    mass: 0.11
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj24
    shape: box
    size: [0.038, 0.038, 0.075]
    position: [0.412, -0.2175, 0.1375]
    yaw: -0.428
    on: table
    mass: 0.09
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj25
    shape: cylinder
    radius: 0.0195
    height: 0.074
    position: [0.312, -0.3245, 0.137]
    yaw: 2.749
    on: table
    mass: 0.155
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj26
    shape: cylinder
    radius: 0.014
    height: 0.079
    position: [0.2425, 0.2665, 0.1395]
    yaw: -0.725
    on: table
    mass: 0.085
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj27
    shape: cylinder
    radius: 0.013
    height: 0.106
    position: [0.336, 0.2595, 0.153]
    yaw: 1.098
    on: table
    mass: 0.085
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj28
    shape: cylinder
    radius: 0.014
    height: 0.119
    position: [0.43, 0.3405, 0.1595]
    yaw: -2.559
    on: table
    mass: 0.09
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj29
    shape: box
    size: [0.037, 0.028, 0.067]
    position: [0.438, 0.1345, 0.1335]
    yaw: 1.501
    on: table
    mass: 0.125
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj30
    shape: box
    size: [0.029, 0.037, 0.111]
    position: [0.49, 0.1075, 0.1555]
    yaw: 0.647
    on: table
    mass: 0.085
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj31
    shape: box
    size: [0.038, 0.026, 0.064]
    position: [0.2405, -0.2995, 0.132]
    yaw: -3.023
    on: table
    mass: 0.11
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj32
    shape: cylinder
    radius: 0.0205
    height: 0.119
    position: [0.418, -0.294, 0.1595]
    yaw: 2.978
    on: table
    mass: 0.06
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj33
    shape: box
    size: [0.036, 0.039, 0.099]
    position: [0.337, -0.2175, 0.1495]
    yaw: -1.898
    on: table
    mass: 0.16
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj34
    shape: cylinder
    radius: 0.0165
    height: 0.085
    position: [0.329, 0.3285, 0.1425]
    yaw: 2.099
    on: table
    mass: 0.13
    color: [0.6, 0.6, 0.6, 1]
  - name: obj35
    shape: cylinder
    radius: 0.019
    height: 0.111
    position: [0.3955, 0.1885, 0.1555]
    yaw: -3.014
    on: table
    mass: 0.08
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
goal:
  - (holding ?arm red)
