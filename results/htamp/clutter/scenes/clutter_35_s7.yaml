name: clutter_35_s7_v2
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 7, variant 2."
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
    height: 0.096
    position: [0.419, 0.004, 0.148]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.031, 0.035, 0.103]
    position: [0.4885, 0.017, 0.1515]
    yaw: 0.186
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj02
    shape: cylinder
    radius: 0.016
    height: 0.103
    position: [0.4535, 0.0695, 0.1515]
    yaw: 1.083
    on: table
    mass: 0.05
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj03
    shape: box
    size: [0.025, 0.034, 0.117]
    position: [0.39, 0.071, 0.1585]
    yaw: 1.981
    on: table
    mass: 0.17
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj04
    shape: cylinder
    radius: 0.0135
    height: 0.1
    position: [0.35, 0.0225, 0.15]
    yaw: 2.878
    on: table
    mass: 0.15
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj05
    shape: box
    size: [0.031, 0.035, 0.113]
    position: [0.3615, -0.0385, 0.1565]
    yaw: -2.507185307
    on: table
    mass: 0.13
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj06
    shape: box
    size: [0.034, 0.027, 0.087]
    position: [0.416, -0.0695, 0.1435]
    yaw: -1.609185307
    on: table
    mass: 0.15
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj07
    shape: cylinder
    radius: 0.0145
    height: 0.11
    position: [0.473, -0.0425, 0.155]
    yaw: -0.7121853072
    on: table
    mass: 0.19
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj08
    shape: cylinder
    radius: 0.018
    height: 0.069
    position: [0.497, 0.434, 0.1345]
    yaw: 1.317
    on: table
    mass: 0.07
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj09
    shape: cylinder
    radius: 0.0165
    height: 0.071
    position: [0.456, -0.433, 0.1355]
    yaw: 2.411
    on: table
    mass: 0.13
    color: [0.95, 0.8, 0.15, 1]
  - name: obj10
    shape: box
    size: [0.027, 0.028, 0.075]
    position: [0.4355, 0.455, 0.1375]
    yaw: 2.993
    on: table
    mass: 0.1
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj11
    shape: box
    size: [0.026, 0.031, 0.067]
    position: [0.518, -0.415, 0.1335]
    yaw: -2.274
    on: table
    mass: 0.17
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj12
    shape: cylinder
    radius: 0.013
    height: 0.063
    position: [0.416, 0.409, 0.1315]
    yaw: -0.212
    on: table
    mass: 0.09
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj13
    shape: cylinder
    radius: 0.0185
    height: 0.071
    position: [0.497, -0.453, 0.1355]
    yaw: -0.87
    on: table
    mass: 0.085
    color: [0.9, 0.55, 0.2, 1]
  - name: obj14
    shape: box
    size: [0.033, 0.031, 0.063]
    position: [0.261, 0.339, 0.1315]
    yaw: -2.962
    on: table
    mass: 0.055
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj15
    shape: cylinder
    radius: 0.013
    height: 0.107
    position: [0.3225, -0.327, 0.1535]
    yaw: -2.748
    on: table
    mass: 0.155
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj16
    shape: cylinder
    radius: 0.0195
    height: 0.064
    position: [0.4885, -0.338, 0.132]
    yaw: -0.885
    on: table
    mass: 0.135
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj17
    shape: box
    size: [0.04, 0.027, 0.092]
    position: [0.3125, -0.2565, 0.146]
    yaw: -1.041
    on: table
    mass: 0.09
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj18
    shape: cylinder
    radius: 0.0125
    height: 0.091
    position: [0.382, 0.3075, 0.1455]
    yaw: 1.888
    on: table
    mass: 0.1
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj19
    shape: box
    size: [0.038, 0.042, 0.073]
    position: [0.3585, -0.1525, 0.1365]
    yaw: 2.841
    on: table
    mass: 0.13
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj20
    shape: cylinder
    radius: 0.017
    height: 0.091
    position: [0.48, 0.204, 0.1455]
    yaw: -2.397
    on: table
    mass: 0.185
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj21
    shape: box
    size: [0.026, 0.039, 0.075]
    position: [0.4675, -0.2745, 0.1375]
    yaw: -0.886
    on: table
    mass: 0.08
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj22
    shape: box
    size: [0.027, 0.04, 0.099]
    position: [0.456, -0.197, 0.1495]
    yaw: -0.698
    on: table
    mass: 0.125
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj23
    shape: box
    size: [0.03, 0.027, 0.09]
    position: [0.262, -0.247, 0.145]
    yaw: -1.043
    on: table
    mass: 0.155
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj24
    shape: box
    size: [0.03, 0.027, 0.069]
    position: [0.451, 0.3125, 0.1345]
    yaw: 2.235
    on: table
    mass: 0.175
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj25
    shape: box
    size: [0.026, 0.039, 0.061]
    position: [0.4545, -0.1345, 0.1305]
    yaw: -1.831
    on: table
    mass: 0.14
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj26
    shape: box
    size: [0.041, 0.032, 0.097]
    position: [0.3735, -0.3225, 0.1485]
    yaw: 1.471
    on: table
    mass: 0.055
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj27
    shape: box
    size: [0.032, 0.041, 0.084]
    position: [0.37, -0.2085, 0.142]
    yaw: -1.891
    on: table
    mass: 0.17
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj28
    shape: box
    size: [0.038, 0.037, 0.092]
    position: [0.278, -0.3225, 0.146]
    yaw: -1.64
    on: table
    mass: 0.195
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj29
    shape: cylinder
    radius: 0.016
    height: 0.085
    position: [0.3855, 0.2605, 0.1425]
    yaw: 0.542
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
  - name: obj30
    shape: cylinder
    radius: 0.0165
    height: 0.115
    position: [0.4125, 0.196, 0.1575]
    yaw: -2.306
    on: table
    mass: 0.155
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj31
    shape: box
    size: [0.041, 0.032, 0.103]
    position: [0.452, 0.1475, 0.1515]
    yaw: -1.388
    on: table
    mass: 0.195
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj32
    shape: cylinder
    radius: 0.0185
    height: 0.095
    position: [0.2525, 0.138, 0.1475]
    yaw: 3.109
    on: table
    mass: 0.19
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj33
    shape: box
    size: [0.036, 0.025, 0.078]
    position: [0.4085, -0.235, 0.139]
    yaw: -2.083
    on: table
    mass: 0.18
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj34
    shape: box
    size: [0.041, 0.027, 0.082]
    position: [0.492, -0.0975, 0.141]
    yaw: -2.868
    on: table
    mass: 0.11
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj35
    shape: cylinder
    radius: 0.0185
    height: 0.077
    position: [0.435, 0.2625, 0.1385]
    yaw: 1.153
    on: table
    mass: 0.09
    color: [0.2, 0.7, 0.75, 1]
goal:
  - (holding ?arm red)
