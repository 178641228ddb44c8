name: clutter_30_s17_v5
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 17, variant 5."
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
    radius: 0.019
    height: 0.11
    position: [0.405, 0.011, 0.155]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.035, 0.035, 0.091]
    position: [0.4675, 0.055, 0.1455]
    yaw: 0.614
    on: table
    mass: 0.14
    color: [0.55, 0.35, 0.75, 1]
  - name: obj02
    shape: box
    size: [0.035, 0.032, 0.111]
    position: [0.4095, 0.0885, 0.1555]
    yaw: 1.511
    on: table
    mass: 0.17
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj03
    shape: cylinder
    radius: 0.0165
    height: 0.097
    position: [0.3485, 0.0615, 0.1485]
    yaw: 2.409
    on: table
    mass: 0.135
    color: [0.6, 0.6, 0.6, 1]
  - name: obj04
    shape: box
    size: [0.027, 0.026, 0.119]
    position: [0.331, -0.0015, 0.1595]
    yaw: -2.977185307
    on: table
    mass: 0.19
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj05
    shape: cylinder
    radius: 0.0125
    height: 0.095
    position: [0.37, -0.0515, 0.1475]
    yaw: -2.079185307
    on: table
    mass: 0.16
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj06
    shape: box
    size: [0.03, 0.025, 0.086]
    position: [0.4355, -0.0635, 0.143]
    yaw: -1.181185307
    on: table
    mass: 0.165
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj07
    shape: cylinder
    radius: 0.0135
    height: 0.107
    position: [0.481, -0.011, 0.1535]
    yaw: -0.2841853072
    on: table
    mass: 0.14
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj08
    shape: cylinder
    radius: 0.018
    height: 0.077
    position: [0.506, 0.42, 0.1385]
    yaw: -0.068
    on: table
    mass: 0.195
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj09
    shape: box
    size: [0.04, 0.03, 0.061]
    position: [0.42, -0.436, 0.1305]
    yaw: 1.795
    on: table
    mass: 0.055
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj10
    shape: cylinder
    radius: 0.019
    height: 0.078
    position: [0.424, 0.439, 0.139]
    yaw: 0.906
    on: table
    mass: 0.155
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj11
    shape: cylinder
    radius: 0.017
    height: 0.071
    position: [0.471, -0.4345, 0.1355]
    yaw: 2.762
    on: table
    mass: 0.085
    color: [0.6, 0.6, 0.6, 1]
  - name: obj12
    shape: box
    size: [0.031, 0.034, 0.061]
    position: [0.4735, 0.452, 0.1305]
    yaw: -0.967
    on: table
    mass: 0.19
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj13
    shape: box
    size: [0.029, 0.03, 0.075]
    position: [0.5195, -0.434, 0.1375]
    yaw: 2.913
    on: table
    mass: 0.075
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj14
    shape: cylinder
    radius: 0.015
    height: 0.104
    position: [0.4895, -0.0635, 0.152]
    yaw: 2.386
    on: table
    mass: 0.105
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj15
    shape: cylinder
    radius: 0.014
    height: 0.119
    position: [0.4975, -0.1395, 0.1595]
    yaw: 2.407
    on: table
    mass: 0.165
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj16
    shape: box
    size: [0.033, 0.042, 0.102]
    position: [0.458, -0.274, 0.151]
    yaw: -0.828
    on: table
    mass: 0.165
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj17
    shape: cylinder
    radius: 0.0155
    height: 0.064
    position: [0.3595, 0.324, 0.132]
    yaw: -2.525
    on: table
    mass: 0.065
    color: [0.9, 0.55, 0.2, 1]
    features: [small, light]
  - name: obj18
    shape: cylinder
    radius: 0.0155
    height: 0.097
    position: [0.489, 0.1255, 0.1485]
    yaw: -1.621
    on: table
    mass: 0.19
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj19
    shape: box
    size: [0.038, 0.032, 0.103]
    position: [0.3795, 0.2185, 0.1515]
    yaw: -1.178
    on: table
    mass: 0.135
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj20
    shape: cylinder
    radius: 0.0185
    height: 0.093
    position: [0.4125, 0.3105, 0.1465]
    yaw: -0.019
    on: table
    mass: 0.2
    color: [0.45, 0.3, 0.2, 1]
    features: [heavy]
  - name: obj21
    shape: cylinder
    radius: 0.014
    height: 0.091
    position: [0.4125, -0.2605, 0.1455]
    yaw: -0.537
    on: table
    mass: 0.185
    color: [0.45, 0.3, 0.2, 1]
    features: [small, heavy]
  - name: obj22
    shape: box
    size: [0.041, 0.032, 0.099]
    position: [0.2465, -0.292, 0.1495]
    yaw: 0.949
    on: table
    mass: 0.08
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj23
    shape: cylinder
    radius: 0.018
    height: 0.073
    position: [0.441, 0.258, 0.1365]
    yaw: 2.785
    on: table
    mass: 0.17
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj24
    shape: box
    size: [0.039, 0.039, 0.079]
    position: [0.4205, -0.3305, 0.1395]
    yaw: 2.348
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj25
    shape: cylinder
    radius: 0.0185
    height: 0.099
    position: [0.4295, -0.148, 0.1495]
    yaw: 2.37
    on: table
    mass: 0.125
    color: [0.2, 0.7, 0.75, 1]
  - name: obj26
    shape: box
    size: [0.03, 0.04, 0.094]
    position: [0.317, -0.3025, 0.147]
    yaw: 3.004
    on: table
    mass: 0.06
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj27
    shape: box
    size: [0.027, 0.027, 0.1]
    position: [0.2665, 0.2405, 0.15]
    yaw: 2.157
    on: table
    mass: 0.17
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj28
    shape: box
    size: [0.036, 0.036, 0.095]
    position: [0.375, -0.29, 0.1475]
    yaw: 1.73
    on: table
    mass: 0.185
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj29
    shape: box
    size: [0.034, 0.027, 0.066]
    position: [0.234, -0.1445, 0.133]
    yaw: -1.57
    on: table
    mass: 0.17
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj30
    shape: box
    size: [0.03, 0.037, 0.065]
    position: [0.4295, -0.196, 0.1325]
    yaw: -1.287
    on: table
    mass: 0.065
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
goal:
  - (holding ?arm red)
