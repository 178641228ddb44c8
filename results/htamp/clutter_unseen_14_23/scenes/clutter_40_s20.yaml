name: clutter_40_s20_v33
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 40 objects, side grasps only; seed 20, variant 33."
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
    height: 0.103
    position: [0.42, -0.002, 0.1515]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.035, 0.026, 0.087]
    position: [0.4935, 0.0085, 0.1435]
    yaw: 0.141
    on: table
    mass: 0.185
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj02
    shape: box
    size: [0.033, 0.035, 0.096]
    position: [0.456, 0.0595, 0.148]
    yaw: 1.039
    on: table
    mass: 0.11
    color: [0.6, 0.6, 0.6, 1]
  - name: obj03
    shape: cylinder
    radius: 0.0135
    height: 0.105
    position: [0.394, 0.066, 0.1525]
    yaw: 1.936
    on: table
    mass: 0.105
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj04
    shape: cylinder
    radius: 0.014
    height: 0.088
    position: [0.3505, 0.02, 0.144]
    yaw: 2.834
    on: table
    mass: 0.19
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj05
    shape: box
    size: [0.032, 0.032, 0.114]
    position: [0.362, -0.041, 0.157]
    yaw: -2.551185307
    on: table
    mass: 0.1
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj06
    shape: cylinder
    radius: 0.016
    height: 0.086
    position: [0.414, -0.076, 0.143]
    yaw: -1.654185307
    on: table
    mass: 0.14
    color: [0.55, 0.35, 0.75, 1]
  - name: obj07
    shape: box
    size: [0.03, 0.033, 0.106]
    position: [0.4695, -0.0485, 0.153]
    yaw: -0.7561853072
    on: table
    mass: 0.13
    color: [0.45, 0.3, 0.2, 1]
  - name: obj08
    shape: box
    size: [0.039, 0.026, 0.067]
    position: [0.492, 0.4335, 0.1335]
    yaw: -0.784
    on: table
    mass: 0.195
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj09
    shape: box
    size: [0.027, 0.034, 0.068]
    position: [0.4685, -0.44, 0.134]
    yaw: -0.008
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj10
    shape: cylinder
    radius: 0.0195
    height: 0.072
    position: [0.429, 0.4145, 0.136]
    yaw: -0.729
    on: table
    mass: 0.185
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj11
    shape: box
    size: [0.038, 0.033, 0.071]
    position: [0.5125, -0.428, 0.1355]
    yaw: -3.008
    on: table
    mass: 0.195
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj12
    shape: box
    size: [0.035, 0.025, 0.076]
    position: [0.4205, 0.457, 0.138]
    yaw: -3.103
    on: table
    mass: 0.08
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj13
    shape: cylinder
    radius: 0.016
    height: 0.075
    position: [0.422, -0.4465, 0.1375]
    yaw: 1.498
    on: table
    mass: 0.115
    color: [0.15, 0.65, 0.3, 1]
  - name: obj14
    shape: cylinder
    radius: 0.0175
    height: 0.118
    position: [0.3625, -0.333, 0.159]
    yaw: 0.569
    on: table
    mass: 0.12
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj15
    shape: cylinder
    radius: 0.013
    height: 0.093
    position: [0.463, -0.3005, 0.1465]
    yaw: 0.618
    on: table
    mass: 0.105
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj16
    shape: box
    size: [0.033, 0.04, 0.086]
    position: [0.3145, -0.2125, 0.143]
    yaw: -0.053
    on: table
    mass: 0.155
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj17
    shape: box
    size: [0.032, 0.034, 0.094]
    position: [0.2885, -0.2995, 0.147]
    yaw: -1.122
    on: table
    mass: 0.165
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj18
    shape: box
    size: [0.036, 0.029, 0.109]
    position: [0.4945, 0.2675, 0.1545]
    yaw: 2.183
    on: table
    mass: 0.13
    color: [0.6, 0.6, 0.6, 1]
  - name: obj19
    shape: box
    size: [0.025, 0.032, 0.094]
    position: [0.4, -0.29, 0.147]
    yaw: 2.445
    on: table
    mass: 0.17
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj20
    shape: box
    size: [0.033, 0.038, 0.1]
    position: [0.424, -0.127, 0.15]
    yaw: 1.647
    on: table
    mass: 0.1
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj21
    shape: cylinder
    radius: 0.0175
    height: 0.086
    position: [0.4485, 0.334, 0.143]
    yaw: 0.946
    on: table
    mass: 0.085
    color: [0.15, 0.65, 0.3, 1]
  - name: obj22
    shape: cylinder
    radius: 0.0195
    height: 0.084
    position: [0.467, -0.1705, 0.142]
    yaw: -1.805
    on: table
    mass: 0.145
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj23
    shape: box
    size: [0.026, 0.036, 0.101]
    position: [0.3755, 0.326, 0.1505]
    yaw: -1.03
    on: table
    mass: 0.17
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj24
    shape: box
    size: [0.026, 0.04, 0.071]
    position: [0.3595, -0.265, 0.1355]
    yaw: -0.155
    on: table
    mass: 0.075
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj25
    shape: cylinder
    radius: 0.021
    height: 0.083
    position: [0.4245, 0.237, 0.1415]
    yaw: 0.475
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj26
    shape: box
    size: [0.033, 0.028, 0.063]
    position: [0.2695, 0.2955, 0.1315]
    yaw: -0.369
    on: table
    mass: 0.16
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj27
    shape: box
    size: [0.032, 0.033, 0.081]
    position: [0.4535, 0.1125, 0.1405]
    yaw: -1.657
    on: table
    mass: 0.19
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj28
    shape: cylinder
    radius: 0.0195
    height: 0.106
    position: [0.2545, 0.181, 0.153]
    yaw: 2.259
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj29
    shape: cylinder
    radius: 0.0185
    height: 0.089
    position: [0.3625, -0.203, 0.1445]
    yaw: 2.597
    on: table
    mass: 0.19
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj30
    shape: box
    size: [0.029, 0.036, 0.089]
    position: [0.4895, -0.2525, 0.1445]
    yaw: 3.08
    on: table
    mass: 0.055
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj31
    shape: cylinder
    radius: 0.016
    height: 0.076
    position: [0.496, 0.145, 0.138]
    yaw: 0.456
    on: table
    mass: 0.06
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj32
    shape: cylinder
    radius: 0.0145
    height: 0.063
    position: [0.503, 0.205, 0.1315]
    yaw: 2.173
    on: table
    mass: 0.095
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj33
    shape: box
    size: [0.03, 0.03, 0.102]
    position: [0.455, 0.1755, 0.151]
    yaw: 2.41
    on: table
    mass: 0.15
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj34
    shape: box
    size: [0.036, 0.042, 0.077]
    position: [0.365, -0.1485, 0.1385]
    yaw: -1.413
    on: table
    mass: 0.07
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj35
    shape: box
    size: [0.026, 0.033, 0.108]
    position: [0.445, 0.2845, 0.154]
    yaw: 2.751
    on: table
    mass: 0.115
    color: [0.2, 0.45, 0.85, 1]
  - name: obj36
    shape: cylinder
    radius: 0.013
    height: 0.117
    position: [0.256, -0.223, 0.1585]
    yaw: -1.591
    on: table
    mass: 0.075
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj37
    shape: cylinder
    radius: 0.0135
    height: 0.089
    position: [0.3015, -0.166, 0.1445]
    yaw: 1.144
    on: table
    mass: 0.12
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj38
    shape: cylinder
    radius: 0.0205
    height: 0.11
    position: [0.4975, 0.3345, 0.155]
    yaw: -1.412
    on: table
    mass: 0.055
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj39
    shape: box
    size: [0.04, 0.032, 0.068]
    position: [0.428, -0.242, 0.134]
    yaw: -2.061
    on: table
    mass: 0.105
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj40
    shape: cylinder
    radius: 0.013
    height: 0.094
    position: [0.4975, 0.0955, 0.147]
    yaw: -2.429
    on: table
    mass: 0.105
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
goal:
  - (holding ?arm red)
