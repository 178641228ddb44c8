name: clutter_30_s20
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 20."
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
    height: 0.096
    position: [0.411, -0.017, 0.148]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0155
    height: 0.111
    position: [0.478, -0.0025, 0.1555]
    yaw: 0.215
    on: table
    mass: 0.095
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj02
    shape: cylinder
    radius: 0.0145
    height: 0.097
    position: [0.444, 0.0495, 0.1485]
    yaw: 1.113
    on: table
    mass: 0.175
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj03
    shape: cylinder
    radius: 0.0175
    height: 0.101
    position: [0.3785, 0.052, 0.1505]
    yaw: 2.01
    on: table
    mass: 0.1
    color: [0.6, 0.6, 0.6, 1]
  - name: obj04
    shape: cylinder
    radius: 0.014
    height: 0.093
    position: [0.343, -0.001, 0.1465]
    yaw: 2.908
    on: table
    mass: 0.13
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj05
    shape: box
    size: [0.032, 0.033, 0.113]
    position: [0.356, -0.06, 0.1565]
    yaw: -2.477185307
    on: table
    mass: 0.175
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj06
    shape: box
    size: [0.033, 0.026, 0.087]
    position: [0.4105, -0.0885, 0.1435]
    yaw: -1.580185307
    on: table
    mass: 0.055
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj07
    shape: cylinder
    radius: 0.017
    height: 0.106
    position: [0.47, -0.065, 0.153]
    yaw: -0.6821853072
    on: table
    mass: 0.115
    color: [0.9, 0.55, 0.2, 1]
  - name: obj08
    shape: cylinder
    radius: 0.02
    height: 0.068
    position: [0.4735, 0.441, 0.134]
    yaw: 0.967
    on: table
    mass: 0.065
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj09
    shape: box
    size: [0.033, 0.035, 0.076]
    position: [0.432, -0.4195, 0.138]
    yaw: -0.582
    on: table
    mass: 0.16
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj10
    shape: box
    size: [0.039, 0.035, 0.063]
    position: [0.4185, 0.4255, 0.1315]
    yaw: -1.619
    on: table
    mass: 0.185
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj11
    shape: cylinder
    radius: 0.016
    height: 0.064
    position: [0.482, -0.434, 0.132]
    yaw: -0.674
    on: table
    mass: 0.115
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj12
    shape: box
    size: [0.037, 0.037, 0.071]
    position: [0.521, 0.4155, 0.1355]
    yaw: 1.553
    on: table
    mass: 0.185
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj13
    shape: box
    size: [0.035, 0.028, 0.067]
    position: [0.521, -0.453, 0.1335]
    yaw: -1.808
    on: table
    mass: 0.13
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj14
    shape: cylinder
    radius: 0.0205
    height: 0.111
    position: [0.398, 0.3375, 0.1555]
    yaw: -1.605
    on: table
    mass: 0.15
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj15
    shape: box
    size: [0.032, 0.03, 0.115]
    position: [0.409, -0.243, 0.1575]
    yaw: -0.896
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj16
    shape: box
    size: [0.032, 0.034, 0.097]
    position: [0.366, -0.1825, 0.1485]
    yaw: -2.083
    on: table
    mass: 0.17
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj17
    shape: cylinder
    radius: 0.0165
    height: 0.103
    position: [0.394, 0.188, 0.1515]
    yaw: 1.775
    on: table
    mass: 0.055
    color: [0.2, 0.45, 0.85, 1]
    features: [light]
  - name: obj18
    shape: box
    size: [0.031, 0.032, 0.114]
    position: [0.3355, -0.2835, 0.157]
    yaw: 0.114
    on: table
    mass: 0.15
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj19
    shape: cylinder
    radius: 0.0185
    height: 0.098
    position: [0.4495, -0.2755, 0.149]
    yaw: -1.653
    on: table
    mass: 0.055
    color: [0.2, 0.45, 0.85, 1]
    features: [light]
  - name: obj20
    shape: box
    size: [0.034, 0.03, 0.075]
    position: [0.48, 0.1665, 0.1375]
    yaw: -1.724
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
  - name: obj21
    shape: cylinder
    radius: 0.0195
    height: 0.068
    position: [0.379, 0.268, 0.134]
    yaw: -1.868
    on: table
    mass: 0.135
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj22
    shape: box
    size: [0.029, 0.036, 0.064]
    position: [0.245, -0.253, 0.132]
    yaw: -2.465
    on: table
    mass: 0.185
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj23
    shape: box
    size: [0.04, 0.032, 0.101]
    position: [0.47, 0.223, 0.1505]
    yaw: -1.702
    on: table
    mass: 0.11
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj24
    shape: box
    size: [0.041, 0.038, 0.069]
    position: [0.4685, 0.11, 0.1345]
    yaw: -0.963
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj25
    shape: cylinder
    radius: 0.0205
    height: 0.077
    position: [0.3015, 0.3165, 0.1385]
    yaw: -1.849
    on: table
    mass: 0.155
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj26
    shape: box
    size: [0.037, 0.037, 0.084]
    position: [0.372, -0.331, 0.142]
    yaw: 2.606
    on: table
    mass: 0.195
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj27
    shape: box
    size: [0.04, 0.026, 0.098]
    position: [0.3415, -0.233, 0.149]
    yaw: -1.732
    on: table
    mass: 0.07
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj28
    shape: cylinder
    radius: 0.017
    height: 0.073
    position: [0.502, -0.1835, 0.1365]
    yaw: 2.103
    on: table
    mass: 0.095
    color: [0.95, 0.8, 0.15, 1]
  - name: obj29
    shape: cylinder
    radius: 0.0185
    height: 0.107
    position: [0.4335, -0.1655, 0.1535]
    yaw: 0.202
    on: table
    mass: 0.12
    color: [0.45, 0.3, 0.2, 1]
  - name: obj30
    shape: box
    size: [0.032, 0.042, 0.088]
    position: [0.4695, 0.3005, 0.144]
    yaw: 2.2
    on: table
    mass: 0.095
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
goal:
  - (holding ?arm red)
