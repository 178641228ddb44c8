name: clutter_30_s11_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 11, variant 1."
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
    radius: 0.0195
    height: 0.108
    position: [0.415, -0.005, 0.154]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.029, 0.033, 0.103]
    position: [0.459, 0.044, 0.1515]
    yaw: 0.838
    on: table
    mass: 0.13
    color: [0.9, 0.55, 0.2, 1]
  - name: obj02
    shape: box
    size: [0.03, 0.025, 0.117]
    position: [0.4035, 0.065, 0.1585]
    yaw: 1.736
    on: table
    mass: 0.155
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj03
    shape: box
    size: [0.028, 0.032, 0.085]
    position: [0.354, 0.029, 0.1425]
    yaw: 2.633
    on: table
    mass: 0.125
    color: [0.55, 0.35, 0.75, 1]
  - name: obj04
    shape: cylinder
    radius: 0.0165
    height: 0.104
    position: [0.3505, -0.0315, 0.152]
    yaw: -2.752185307
    on: table
    mass: 0.155
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj05
    shape: box
    size: [0.025, 0.026, 0.107]
    position: [0.396, -0.0695, 0.1535]
    yaw: -1.855185307
    on: table
    mass: 0.07
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj06
    shape: box
    size: [0.034, 0.028, 0.113]
    position: [0.4575, -0.0655, 0.1565]
    yaw: -0.9571853072
    on: table
    mass: 0.13
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj07
    shape: cylinder
    radius: 0.014
    height: 0.103
    position: [0.4835, -0.009, 0.1515]
    yaw: -0.05918530718
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj08
    shape: box
    size: [0.027, 0.026, 0.077]
    position: [0.5035, 0.4545, 0.1385]
    yaw: 2.624
    on: table
    mass: 0.2
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj09
    shape: cylinder
    radius: 0.0175
    height: 0.075
    position: [0.447, -0.4405, 0.1375]
    yaw: -1.24
    on: table
    mass: 0.14
    color: [0.6, 0.6, 0.6, 1]
  - name: obj10
    shape: box
    size: [0.039, 0.036, 0.072]
    position: [0.427, 0.433, 0.136]
    yaw: -0.781
    on: table
    mass: 0.14
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj11
    shape: box
    size: [0.027, 0.026, 0.064]
    position: [0.489, -0.413, 0.132]
    yaw: 2.031
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj12
    shape: box
    size: [0.031, 0.042, 0.063]
    position: [0.487, 0.414, 0.1315]
    yaw: -1.728
    on: table
    mass: 0.195
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj13
    shape: cylinder
    radius: 0.0155
    height: 0.079
    position: [0.5085, -0.459, 0.1395]
    yaw: -0.113
    on: table
    mass: 0.075
    color: [0.2, 0.45, 0.85, 1]
    features: [light]
  - name: obj14
    shape: cylinder
    radius: 0.018
    height: 0.07
    position: [0.3085, 0.2075, 0.135]
    yaw: -1.151
    on: table
    mass: 0.12
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj15
    shape: box
    size: [0.028, 0.028, 0.113]
    position: [0.4215, 0.2015, 0.1565]
    yaw: -1.066
    on: table
    mass: 0.155
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj16
    shape: cylinder
    radius: 0.019
    height: 0.102
    position: [0.41, 0.1315, 0.151]
    yaw: 1.462
    on: table
    mass: 0.095
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj17
    shape: cylinder
    radius: 0.0205
    height: 0.077
    position: [0.318, 0.2595, 0.1385]
    yaw: 0.564
    on: table
    mass: 0.105
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj18
    shape: cylinder
    radius: 0.019
    height: 0.09
    position: [0.493, 0.1575, 0.145]
    yaw: 0.949
    on: table
    mass: 0.15
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj19
    shape: cylinder
    radius: 0.02
    height: 0.086
    position: [0.4195, 0.2945, 0.143]
    yaw: 2.758
    on: table
    mass: 0.1
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj20
    shape: box
    size: [0.027, 0.039, 0.088]
    position: [0.2465, 0.3315, 0.144]
    yaw: 1.614
    on: table
    mass: 0.095
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj21
    shape: cylinder
    radius: 0.0135
    height: 0.068
    position: [0.4875, -0.3405, 0.134]
    yaw: 1.009
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj22
    shape: box
    size: [0.028, 0.026, 0.086]
    position: [0.476, 0.3405, 0.143]
    yaw: -1.554
    on: table
    mass: 0.065
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj23
    shape: cylinder
    radius: 0.013
    height: 0.073
    position: [0.476, 0.235, 0.1365]
    yaw: 1.728
    on: table
    mass: 0.115
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj24
    shape: cylinder
    radius: 0.0175
    height: 0.097
    position: [0.4505, 0.1005, 0.1485]
    yaw: 1.585
    on: table
    mass: 0.065
    color: [0.2, 0.45, 0.85, 1]
    features: [light]
  - name: obj25
    shape: cylinder
    radius: 0.0185
    height: 0.103
    position: [0.4275, -0.318, 0.1515]
    yaw: 1.37
    on: table
    mass: 0.08
    color: [0.9, 0.55, 0.2, 1]
    features: [light]
  - name: obj26
    shape: cylinder
    radius: 0.0195
    height: 0.061
    position: [0.447, -0.2145, 0.1305]
    yaw: -1.881
    on: table
    mass: 0.195
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj27
    shape: box
    size: [0.03, 0.042, 0.078]
    position: [0.3455, 0.156, 0.139]
    yaw: -2.373
    on: table
    mass: 0.165
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj28
    shape: cylinder
    radius: 0.0195
    height: 0.098
    position: [0.4285, -0.269, 0.149]
    yaw: -0.251
    on: table
    mass: 0.16
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj29
    shape: box
    size: [0.039, 0.028, 0.108]
    position: [0.363, -0.3325, 0.154]
    yaw: 0.76
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj30
    shape: box
    size: [0.03, 0.038, 0.084]
    position: [0.4875, -0.134, 0.142]
    yaw: -2.125
    on: table
    mass: 0.12
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
goal:
  - (holding ?arm red)
