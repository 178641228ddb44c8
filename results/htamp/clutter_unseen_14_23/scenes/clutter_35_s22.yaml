name: clutter_35_s22
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 22."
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
    height: 0.109
    position: [0.38, 0.028, 0.1545]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0135
    height: 0.116
    position: [0.4515, 0.046, 0.158]
    yaw: 0.248
    on: table
    mass: 0.1
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj02
    shape: box
    size: [0.03, 0.031, 0.091]
    position: [0.409, 0.0915, 0.1455]
    yaw: 1.146
    on: table
    mass: 0.19
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj03
    shape: box
    size: [0.028, 0.031, 0.106]
    position: [0.348, 0.0905, 0.153]
    yaw: 2.043
    on: table
    mass: 0.17
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj04
    shape: cylinder
    radius: 0.017
    height: 0.093
    position: [0.309, 0.0425, 0.1465]
    yaw: 2.941
    on: table
    mass: 0.175
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj05
    shape: box
    size: [0.025, 0.028, 0.085]
    position: [0.327, -0.0165, 0.1425]
    yaw: -2.445185307
    on: table
    mass: 0.07
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj06
    shape: cylinder
    radius: 0.0145
    height: 0.116
    position: [0.3815, -0.044, 0.158]
    yaw: -1.547185307
    on: table
    mass: 0.115
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj07
    shape: box
    size: [0.025, 0.032, 0.092]
    position: [0.433, -0.012, 0.146]
    yaw: -0.6491853072
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj08
    shape: cylinder
    radius: 0.013
    height: 0.077
    position: [0.477, 0.4285, 0.1385]
    yaw: 2.44
    on: table
    mass: 0.135
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj09
    shape: cylinder
    radius: 0.02
    height: 0.075
    position: [0.4215, -0.4345, 0.1375]
    yaw: 1.102
    on: table
    mass: 0.06
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj10
    shape: cylinder
    radius: 0.015
    height: 0.066
    position: [0.439, 0.4345, 0.133]
    yaw: -1.27
    on: table
    mass: 0.165
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj11
    shape: cylinder
    radius: 0.015
    height: 0.076
    position: [0.5075, -0.413, 0.138]
    yaw: 2.782
    on: table
    mass: 0.055
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj12
    shape: box
    size: [0.036, 0.026, 0.07]
    position: [0.5225, 0.42, 0.135]
    yaw: -1.436
    on: table
    mass: 0.13
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj13
    shape: box
    size: [0.042, 0.026, 0.061]
    position: [0.4735, -0.4495, 0.1305]
    yaw: -1.277
    on: table
    mass: 0.155
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj14
    shape: box
    size: [0.033, 0.036, 0.074]
    position: [0.2525, -0.2305, 0.137]
    yaw: -1.627
    on: table
    mass: 0.12
    color: [0.55, 0.35, 0.75, 1]
  - name: obj15
    shape: box
    size: [0.029, 0.037, 0.086]
    position: [0.4035, -0.2235, 0.143]
    yaw: 0.871
    on: table
    mass: 0.075
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj16
    shape: box
    size: [0.033, 0.028, 0.107]
    position: [0.3315, -0.3405, 0.1535]
    yaw: 0.116
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj17
    shape: box
    size: [0.04, 0.036, 0.072]
    position: [0.4945, 0.001, 0.136]
    yaw: 2.08
    on: table
    mass: 0.145
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj18
    shape: box
    size: [0.038, 0.031, 0.061]
    position: [0.4345, 0.224, 0.1305]
    yaw: 2.44
    on: table
    mass: 0.05
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj19
    shape: cylinder
    radius: 0.02
    height: 0.105
    position: [0.3125, -0.2125, 0.1525]
    yaw: 2.799
    on: table
    mass: 0.08
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj20
    shape: box
    size: [0.036, 0.028, 0.072]
    position: [0.4625, -0.1985, 0.136]
    yaw: 1.877
    on: table
    mass: 0.055
    color: [0.6, 0.6, 0.6, 1]
    features: [light]
  - name: obj21
    shape: box
    size: [0.03, 0.029, 0.115]
    position: [0.4605, -0.3095, 0.1575]
    yaw: 3.097
    on: table
    mass: 0.19
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj22
    shape: box
    size: [0.026, 0.039, 0.093]
    position: [0.4955, -0.1585, 0.1465]
    yaw: -1.186
    on: table
    mass: 0.055
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj23
    shape: box
    size: [0.031, 0.029, 0.068]
    position: [0.361, 0.3325, 0.134]
    yaw: 1.545
    on: table
    mass: 0.165
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj24
    shape: cylinder
    radius: 0.018
    height: 0.087
    position: [0.4005, 0.2975, 0.1435]
    yaw: -3.038
    on: table
    mass: 0.085
    color: [0.9, 0.55, 0.2, 1]
  - name: obj25
    shape: box
    size: [0.029, 0.037, 0.117]
    position: [0.4115, -0.164, 0.1585]
    yaw: -0.279
    on: table
    mass: 0.15
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj26
    shape: box
    size: [0.042, 0.033, 0.095]
    position: [0.488, 0.167, 0.1475]
    yaw: 1.173
    on: table
    mass: 0.06
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj27
    shape: cylinder
    radius: 0.017
    height: 0.098
    position: [0.4555, -0.072, 0.149]
    yaw: -1.074
    on: table
    mass: 0.195
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj28
    shape: box
    size: [0.042, 0.027, 0.085]
    position: [0.481, 0.2945, 0.1425]
    yaw: -1.509
    on: table
    mass: 0.19
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj29
    shape: box
    size: [0.031, 0.026, 0.115]
    position: [0.4095, 0.1805, 0.1575]
    yaw: -0.915
    on: table
    mass: 0.08
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj30
    shape: cylinder
    radius: 0.017
    height: 0.105
    position: [0.3705, -0.096, 0.1525]
    yaw: 2.769
    on: table
    mass: 0.075
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj31
    shape: box
    size: [0.029, 0.028, 0.065]
    position: [0.498, -0.243, 0.1325]
    yaw: -0.183
    on: table
    mass: 0.09
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj32
    shape: box
    size: [0.035, 0.032, 0.07]
    position: [0.277, -0.1685, 0.135]
    yaw: 2.538
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj33
    shape: box
    size: [0.036, 0.031, 0.079]
    position: [0.3995, -0.3125, 0.1395]
    yaw: -2.632
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj34
    shape: cylinder
    radius: 0.016
    height: 0.08
    position: [0.393, 0.247, 0.14]
    yaw: 1.276
    on: table
    mass: 0.15
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj35
    shape: box
    size: [0.041, 0.03, 0.12]
    position: [0.353, -0.1485, 0.16]
    yaw: 1.491
    on: table
    mass: 0.095
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
goal:
  - (holding ?arm red)
