name: clutter_30_s10_v18
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 10, variant 18."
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
    height: 0.107
    position: [0.407, -0.027, 0.1535]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.029, 0.034, 0.1]
    position: [0.4665, 0.0155, 0.15]
    yaw: 0.624
    on: table
    mass: 0.09
    color: [0.9, 0.55, 0.2, 1]
  - name: obj02
    shape: cylinder
    radius: 0.0125
    height: 0.097
    position: [0.4105, 0.0455, 0.1485]
    yaw: 1.522
    on: table
    mass: 0.1
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj03
    shape: box
    size: [0.032, 0.031, 0.118]
    position: [0.354, 0.0195, 0.159]
    yaw: 2.419
    on: table
    mass: 0.1
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj04
    shape: cylinder
    radius: 0.0175
    height: 0.104
    position: [0.335, -0.0395, 0.152]
    yaw: -2.966185307
    on: table
    mass: 0.195
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj05
    shape: cylinder
    radius: 0.0125
    height: 0.091
    position: [0.3715, -0.092, 0.1455]
    yaw: -2.069185307
    on: table
    mass: 0.145
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj06
    shape: box
    size: [0.027, 0.026, 0.103]
    position: [0.4345, -0.0915, 0.1515]
    yaw: -1.171185307
    on: table
    mass: 0.115
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj07
    shape: box
    size: [0.035, 0.032, 0.111]
    position: [0.479, -0.047, 0.1555]
    yaw: -0.2731853072
    on: table
    mass: 0.11
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj08
    shape: cylinder
    radius: 0.017
    height: 0.067
    position: [0.4795, 0.412, 0.1335]
    yaw: 2.539
    on: table
    mass: 0.06
    color: [0.9, 0.55, 0.2, 1]
    features: [small, light]
  - name: obj09
    shape: box
    size: [0.03, 0.026, 0.074]
    position: [0.4635, -0.4485, 0.137]
    yaw: 0.001
    on: table
    mass: 0.185
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj10
    shape: cylinder
    radius: 0.02
    height: 0.065
    position: [0.443, 0.4535, 0.1325]
    yaw: 2.176
    on: table
    mass: 0.115
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj11
    shape: box
    size: [0.03, 0.025, 0.064]
    position: [0.428, -0.415, 0.132]
    yaw: -2.382
    on: table
    mass: 0.17
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj12
    shape: cylinder
    radius: 0.0165
    height: 0.073
    position: [0.5185, 0.4455, 0.1365]
    yaw: -0.978
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj13
    shape: cylinder
    radius: 0.014
    height: 0.062
    position: [0.5245, -0.458, 0.131]
    yaw: -1.772
    on: table
    mass: 0.16
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj14
    shape: box
    size: [0.026, 0.04, 0.101]
    position: [0.245, -0.3305, 0.1505]
    yaw: -1.913
    on: table
    mass: 0.13
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj15
    shape: box
    size: [0.037, 0.028, 0.065]
    position: [0.309, 0.278, 0.1325]
    yaw: -0.561
    on: table
    mass: 0.155
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj16
    shape: box
    size: [0.031, 0.041, 0.061]
    position: [0.249, -0.1405, 0.1305]
    yaw: -0.57
    on: table
    mass: 0.145
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj17
    shape: cylinder
    radius: 0.0195
    height: 0.113
    position: [0.4205, 0.146, 0.1565]
    yaw: -2.925
    on: table
    mass: 0.065
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj18
    shape: box
    size: [0.032, 0.03, 0.073]
    position: [0.281, 0.2335, 0.1365]
    yaw: 2.861
    on: table
    mass: 0.095
    color: [0.6, 0.6, 0.6, 1]
  - name: obj19
    shape: box
    size: [0.041, 0.028, 0.064]
    position: [0.4125, -0.197, 0.132]
    yaw: 2.173
    on: table
    mass: 0.12
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj20
    shape: cylinder
    radius: 0.0145
    height: 0.101
    position: [0.4815, -0.259, 0.1505]
    yaw: 0.593
    on: table
    mass: 0.12
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj21
    shape: cylinder
    radius: 0.0185
    height: 0.109
    position: [0.487, 0.265, 0.1545]
    yaw: 1.475
    on: table
    mass: 0.195
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj22
    shape: cylinder
    radius: 0.0185
    height: 0.08
    position: [0.374, -0.267, 0.14]
    yaw: 2.001
    on: table
    mass: 0.145
    color: [0.55, 0.35, 0.75, 1]
  - name: obj23
    shape: cylinder
    radius: 0.014
    height: 0.079
    position: [0.364, 0.2505, 0.1395]
    yaw: 0.52
    on: table
    mass: 0.065
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj24
    shape: box
    size: [0.04, 0.032, 0.082]
    position: [0.4035, 0.3255, 0.141]
    yaw: 0.494
    on: table
    mass: 0.11
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj25
    shape: box
    size: [0.03, 0.036, 0.064]
    position: [0.3305, 0.336, 0.132]
    yaw: 0.252
    on: table
    mass: 0.08
    color: [0.9, 0.55, 0.2, 1]
    features: [small, light]
  - name: obj26
    shape: cylinder
    radius: 0.0175
    height: 0.099
    position: [0.449, -0.293, 0.1495]
    yaw: -1.264
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
  - name: obj27
    shape: box
    size: [0.038, 0.034, 0.094]
    position: [0.4815, 0.1635, 0.147]
    yaw: 0.123
    on: table
    mass: 0.09
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj28
    shape: cylinder
    radius: 0.0155
    height: 0.099
    position: [0.346, -0.3035, 0.1495]
    yaw: -0.913
    on: table
    mass: 0.09
    color: [0.2, 0.45, 0.85, 1]
  - name: obj29
    shape: box
    size: [0.032, 0.028, 0.105]
    position: [0.4805, -0.146, 0.1525]
    yaw: 1.306
    on: table
    mass: 0.085
    color: [0.45, 0.3, 0.2, 1]
  - name: obj30
    shape: box
    size: [0.037, 0.03, 0.12]
    position: [0.4275, -0.2445, 0.16]
    yaw: -2.599
    on: table
    mass: 0.125
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
goal:
  - (holding ?arm red)
