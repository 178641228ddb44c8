name: clutter_30_s8_v2
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 8, variant 2."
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
    height: 0.099
    position: [0.4, -0.009, 0.1495]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0165
    height: 0.088
    position: [0.474, 0.0075, 0.144]
    yaw: 0.218
    on: table
    mass: 0.195
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj02
    shape: box
    size: [0.034, 0.026, 0.108]
    position: [0.4315, 0.056, 0.154]
    yaw: 1.116
    on: table
    mass: 0.07
    color: [0.6, 0.6, 0.6, 1]
    features: [light]
  - name: obj03
    shape: box
    size: [0.032, 0.035, 0.085]
    position: [0.3685, 0.057, 0.1425]
    yaw: 2.013
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
  - name: obj04
    shape: box
    size: [0.031, 0.033, 0.12]
    position: [0.326, 0.0085, 0.16]
    yaw: 2.911
    on: table
    mass: 0.155
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj05
    shape: cylinder
    radius: 0.016
    height: 0.117
    position: [0.341, -0.0555, 0.1585]
    yaw: -2.475185307
    on: table
    mass: 0.065
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj06
    shape: box
    size: [0.026, 0.026, 0.086]
    position: [0.3995, -0.0825, 0.143]
    yaw: -1.577185307
    on: table
    mass: 0.15
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj07
    shape: box
    size: [0.029, 0.031, 0.102]
    position: [0.454, -0.0525, 0.151]
    yaw: -0.6801853072
    on: table
    mass: 0.135
    color: [0.55, 0.35, 0.75, 1]
  - name: obj08
    shape: cylinder
    radius: 0.0155
    height: 0.063
    position: [0.462, 0.4215, 0.1315]
    yaw: -2.256
    on: table
    mass: 0.2
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj09
    shape: cylinder
    radius: 0.0145
    height: 0.08
    position: [0.471, -0.411, 0.14]
    yaw: 2.424
    on: table
    mass: 0.095
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj10
    shape: box
    size: [0.04, 0.039, 0.069]
    position: [0.5045, 0.4395, 0.1345]
    yaw: -2.762
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj11
    shape: cylinder
    radius: 0.0195
    height: 0.074
    position: [0.427, -0.424, 0.137]
    yaw: 1.638
    on: table
    mass: 0.145
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj12
    shape: box
    size: [0.032, 0.035, 0.061]
    position: [0.4235, 0.4385, 0.1305]
    yaw: 2.883
    on: table
    mass: 0.05
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj13
    shape: box
    size: [0.026, 0.034, 0.066]
    position: [0.511, -0.4235, 0.133]
    yaw: -0.646
    on: table
    mass: 0.14
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj14
    shape: cylinder
    radius: 0.0135
    height: 0.112
    position: [0.2685, 0.0975, 0.156]
    yaw: 2.121
    on: table
    mass: 0.195
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj15
    shape: box
    size: [0.041, 0.038, 0.068]
    position: [0.403, 0.1815, 0.134]
    yaw: 1.687
    on: table
    mass: 0.185
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj16
    shape: box
    size: [0.038, 0.027, 0.094]
    position: [0.373, -0.193, 0.147]
    yaw: 2.845
    on: table
    mass: 0.155
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj17
    shape: box
    size: [0.037, 0.03, 0.073]
    position: [0.416, 0.314, 0.1365]
    yaw: 1.974
    on: table
    mass: 0.2
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj18
    shape: cylinder
    radius: 0.017
    height: 0.102
    position: [0.473, -0.3415, 0.151]
    yaw: 2.487
    on: table
    mass: 0.19
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj19
    shape: cylinder
    radius: 0.0185
    height: 0.073
    position: [0.4805, -0.182, 0.1365]
    yaw: -2.899
    on: table
    mass: 0.08
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj20
    shape: cylinder
    radius: 0.0145
    height: 0.117
    position: [0.3695, -0.1335, 0.1585]
    yaw: 1.406
    on: table
    mass: 0.06
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj21
    shape: box
    size: [0.035, 0.04, 0.102]
    position: [0.427, -0.2305, 0.151]
    yaw: 1.786
    on: table
    mass: 0.19
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj22
    shape: cylinder
    radius: 0.0145
    height: 0.083
    position: [0.484, 0.065, 0.1415]
    yaw: 0.475
    on: table
    mass: 0.055
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj23
    shape: cylinder
    radius: 0.016
    height: 0.085
    position: [0.2935, 0.319, 0.1425]
    yaw: 0.119
    on: table
    mass: 0.175
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj24
    shape: cylinder
    radius: 0.019
    height: 0.094
    position: [0.3635, 0.2535, 0.147]
    yaw: -2.592
    on: table
    mass: 0.075
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj25
    shape: cylinder
    radius: 0.0185
    height: 0.101
    position: [0.485, 0.144, 0.1505]
    yaw: 1.099
    on: table
    mass: 0.13
    color: [0.15, 0.65, 0.3, 1]
  - name: obj26
    shape: box
    size: [0.027, 0.029, 0.11]
    position: [0.3865, -0.321, 0.155]
    yaw: -0.775
    on: table
    mass: 0.135
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj27
    shape: box
    size: [0.028, 0.034, 0.071]
    position: [0.29, -0.293, 0.1355]
    yaw: 1.304
    on: table
    mass: 0.125
    color: [0.6, 0.6, 0.6, 1]
  - name: obj28
    shape: box
    size: [0.033, 0.035, 0.078]
    position: [0.435, 0.248, 0.139]
    yaw: 2.046
    on: table
    mass: 0.12
    color: [0.55, 0.35, 0.75, 1]
  - name: obj29
    shape: cylinder
    radius: 0.017
    height: 0.07
    position: [0.5015, -0.2335, 0.135]
    yaw: -0.659
    on: table
    mass: 0.165
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj30
    shape: cylinder
    radius: 0.017
    height: 0.115
    position: [0.453, 0.101, 0.1575]
    yaw: -2.444
    on: table
    mass: 0.105
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
goal:
  - (holding ?arm red)
