name: clutter_35_s8_v5
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 8, variant 5."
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
    height: 0.101
    position: [0.408, 0.028, 0.1505]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0145
    height: 0.087
    position: [0.475, 0.0395, 0.1435]
    yaw: 0.173
    on: table
    mass: 0.105
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj02
    shape: cylinder
    radius: 0.0165
    height: 0.102
    position: [0.441, 0.0885, 0.151]
    yaw: 1.07
    on: table
    mass: 0.175
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj03
    shape: cylinder
    radius: 0.014
    height: 0.096
    position: [0.3825, 0.088, 0.148]
    yaw: 1.968
    on: table
    mass: 0.075
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj04
    shape: cylinder
    radius: 0.014
    height: 0.112
    position: [0.3425, 0.0465, 0.156]
    yaw: 2.866
    on: table
    mass: 0.145
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj05
    shape: box
    size: [0.026, 0.027, 0.097]
    position: [0.3555, -0.0095, 0.1485]
    yaw: -2.520185307
    on: table
    mass: 0.135
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj06
    shape: cylinder
    radius: 0.0165
    height: 0.118
    position: [0.4045, -0.038, 0.159]
    yaw: -1.622185307
    on: table
    mass: 0.155
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj07
    shape: box
    size: [0.03, 0.036, 0.115]
    position: [0.459, -0.017, 0.1575]
    yaw: -0.7251853072
    on: table
    mass: 0.135
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj08
    shape: box
    size: [0.038, 0.029, 0.061]
    position: [0.4155, 0.4515, 0.1305]
    yaw: 1.584
    on: table
    mass: 0.155
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj09
    shape: box
    size: [0.032, 0.041, 0.065]
    position: [0.466, -0.4295, 0.1325]
    yaw: -0.586
    on: table
    mass: 0.15
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.018
    height: 0.075
    position: [0.501, 0.423, 0.1375]
    yaw: 2.415
    on: table
    mass: 0.06
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj11
    shape: box
    size: [0.037, 0.033, 0.07]
    position: [0.52, -0.453, 0.135]
    yaw: -0.003
    on: table
    mass: 0.065
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj12
    shape: cylinder
    radius: 0.018
    height: 0.078
    position: [0.4545, 0.4165, 0.139]
    yaw: -1.529
    on: table
    mass: 0.09
    color: [0.2, 0.7, 0.75, 1]
  - name: obj13
    shape: box
    size: [0.036, 0.029, 0.066]
    position: [0.52, -0.4105, 0.133]
    yaw: -3.088
    on: table
    mass: 0.16
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj14
    shape: cylinder
    radius: 0.013
    height: 0.116
    position: [0.429, -0.104, 0.158]
    yaw: -1.701
    on: table
    mass: 0.18
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj15
    shape: box
    size: [0.041, 0.026, 0.077]
    position: [0.405, -0.197, 0.1385]
    yaw: -1.468
    on: table
    mass: 0.115
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj16
    shape: cylinder
    radius: 0.018
    height: 0.117
    position: [0.2565, 0.309, 0.1585]
    yaw: -0.341
    on: table
    mass: 0.085
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj17
    shape: cylinder
    radius: 0.017
    height: 0.101
    position: [0.474, -0.2495, 0.1505]
    yaw: 2.918
    on: table
    mass: 0.05
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj18
    shape: box
    size: [0.031, 0.032, 0.11]
    position: [0.4995, -0.135, 0.155]
    yaw: -2.887
    on: table
    mass: 0.19
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj19
    shape: cylinder
    radius: 0.013
    height: 0.09
    position: [0.367, -0.2905, 0.145]
    yaw: -2.586
    on: table
    mass: 0.08
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj20
    shape: cylinder
    radius: 0.0135
    height: 0.077
    position: [0.3655, 0.3385, 0.1385]
    yaw: -2.974
    on: table
    mass: 0.06
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj21
    shape: cylinder
    radius: 0.0155
    height: 0.084
    position: [0.433, -0.272, 0.142]
    yaw: 0.41
    on: table
    mass: 0.09
    color: [0.2, 0.45, 0.85, 1]
  - name: obj22
    shape: cylinder
    radius: 0.02
    height: 0.077
    position: [0.4575, 0.1925, 0.1385]
    yaw: -1.695
    on: table
    mass: 0.12
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj23
    shape: cylinder
    radius: 0.0155
    height: 0.065
    position: [0.388, -0.0775, 0.1325]
    yaw: -2.05
    on: table
    mass: 0.14
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj24
    shape: box
    size: [0.031, 0.034, 0.113]
    position: [0.338, -0.1405, 0.1565]
    yaw: 0.304
    on: table
    mass: 0.14
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj25
    shape: box
    size: [0.028, 0.038, 0.081]
    position: [0.308, -0.312, 0.1405]
    yaw: 0.477
    on: table
    mass: 0.19
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj26
    shape: cylinder
    radius: 0.0205
    height: 0.106
    position: [0.419, 0.299, 0.153]
    yaw: 2.031
    on: table
    mass: 0.175
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj27
    shape: box
    size: [0.031, 0.041, 0.093]
    position: [0.4645, 0.33, 0.1465]
    yaw: -2.358
    on: table
    mass: 0.18
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj28
    shape: box
    size: [0.034, 0.038, 0.101]
    position: [0.494, 0.1375, 0.1505]
    yaw: -0.218
    on: table
    mass: 0.19
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj29
    shape: box
    size: [0.027, 0.038, 0.101]
    position: [0.272, -0.196, 0.1505]
    yaw: 1.982
    on: table
    mass: 0.065
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj30
    shape: box
    size: [0.038, 0.032, 0.115]
    position: [0.459, -0.1945, 0.1575]
    yaw: -1.597
    on: table
    mass: 0.05
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj31
    shape: cylinder
    radius: 0.019
    height: 0.1
    position: [0.357, -0.3325, 0.15]
    yaw: 0.694
    on: table
    mass: 0.1
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj32
    shape: cylinder
    radius: 0.0165
    height: 0.119
    position: [0.4885, -0.3415, 0.1595]
    yaw: -2.518
    on: table
    mass: 0.195
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj33
    shape: cylinder
    radius: 0.0185
    height: 0.092
    position: [0.3465, -0.223, 0.146]
    yaw: 0.335
    on: table
    mass: 0.195
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj34
    shape: cylinder
    radius: 0.0135
    height: 0.11
    position: [0.447, 0.25, 0.155]
    yaw: 2.329
    on: table
    mass: 0.125
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj35
    shape: box
    size: [0.027, 0.03, 0.081]
    position: [0.2775, -0.2665, 0.1405]
    yaw: -3.014
    on: table
    mass: 0.08
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
goal:
  - (holding ?arm red)
