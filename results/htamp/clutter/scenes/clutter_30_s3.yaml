name: clutter_30_s3
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 3."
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
    height: 0.097
    position: [0.392, 0.006, 0.1485]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.014
    height: 0.115
    position: [0.4515, 0.0445, 0.1575]
    yaw: 0.57
    on: table
    mass: 0.055
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj02
    shape: box
    size: [0.033, 0.026, 0.086]
    position: [0.399, 0.076, 0.143]
    yaw: 1.468
    on: table
    mass: 0.09
    color: [0.2, 0.7, 0.75, 1]
  - name: obj03
    shape: cylinder
    radius: 0.016
    height: 0.113
    position: [0.341, 0.056, 0.1565]
    yaw: 2.366
    on: table
    mass: 0.07
    color: [0.2, 0.45, 0.85, 1]
    features: [big, light]
  - name: obj04
    shape: cylinder
    radius: 0.0135
    height: 0.119
    position: [0.3265, -0.002, 0.1595]
    yaw: -3.020185307
    on: table
    mass: 0.145
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj05
    shape: cylinder
    radius: 0.0155
    height: 0.106
    position: [0.3545, -0.0545, 0.153]
    yaw: -2.122185307
    on: table
    mass: 0.06
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj06
    shape: box
    size: [0.029, 0.031, 0.106]
    position: [0.4155, -0.059, 0.153]
    yaw: -1.225185307
    on: table
    mass: 0.1
    color: [0.9, 0.55, 0.2, 1]
  - name: obj07
    shape: box
    size: [0.027, 0.027, 0.091]
    position: [0.457, -0.016, 0.1455]
    yaw: -0.3271853072
    on: table
    mass: 0.185
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj08
    shape: cylinder
    radius: 0.0175
    height: 0.062
    position: [0.513, 0.4535, 0.131]
    yaw: -1.021
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [small, light]
  - name: obj09
    shape: cylinder
    radius: 0.0125
    height: 0.077
    position: [0.4305, -0.457, 0.1385]
    yaw: 1.901
    on: table
    mass: 0.075
    color: [0.2, 0.45, 0.85, 1]
    features: [small, light]
  - name: obj10
    shape: box
    size: [0.037, 0.041, 0.063]
    position: [0.454, 0.44, 0.1315]
    yaw: -0.077
    on: table
    mass: 0.065
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj11
    shape: cylinder
    radius: 0.018
    height: 0.077
    position: [0.457, -0.4205, 0.1385]
    yaw: -0.526
    on: table
    mass: 0.17
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj12
    shape: cylinder
    radius: 0.0155
    height: 0.065
    position: [0.5195, 0.4105, 0.1325]
    yaw: -0.975
    on: table
    mass: 0.12
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj13
    shape: cylinder
    radius: 0.0145
    height: 0.065
    position: [0.5095, -0.457, 0.1325]
    yaw: 2.645
    on: table
    mass: 0.115
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj14
    shape: box
    size: [0.031, 0.026, 0.061]
    position: [0.4695, 0.262, 0.1305]
    yaw: -2.721
    on: table
    mass: 0.105
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj15
    shape: cylinder
    radius: 0.0125
    height: 0.101
    position: [0.5, 0.057, 0.1505]
    yaw: -2.624
    on: table
    mass: 0.05
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj16
    shape: cylinder
    radius: 0.0145
    height: 0.076
    position: [0.4525, 0.119, 0.138]
    yaw: -0.675
    on: table
    mass: 0.115
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj17
    shape: cylinder
    radius: 0.016
    height: 0.065
    position: [0.375, -0.3355, 0.1325]
    yaw: -0.908
    on: table
    mass: 0.055
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj18
    shape: box
    size: [0.037, 0.034, 0.106]
    position: [0.274, 0.297, 0.153]
    yaw: 0.525
    on: table
    mass: 0.15
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj19
    shape: box
    size: [0.033, 0.036, 0.07]
    position: [0.4235, -0.3385, 0.135]
    yaw: 3.116
    on: table
    mass: 0.135
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj20
    shape: box
    size: [0.039, 0.036, 0.101]
    position: [0.3615, 0.327, 0.1505]
    yaw: 2.908
    on: table
    mass: 0.155
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj21
    shape: box
    size: [0.037, 0.038, 0.078]
    position: [0.4365, -0.136, 0.139]
    yaw: 0.381
    on: table
    mass: 0.095
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj22
    shape: box
    size: [0.028, 0.025, 0.112]
    position: [0.4725, -0.2175, 0.156]
    yaw: 3.059
    on: table
    mass: 0.09
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj23
    shape: cylinder
    radius: 0.017
    height: 0.1
    position: [0.501, 0.006, 0.15]
    yaw: -2.893
    on: table
    mass: 0.175
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj24
    shape: box
    size: [0.026, 0.025, 0.099]
    position: [0.384, 0.1945, 0.1495]
    yaw: 0.609
    on: table
    mass: 0.095
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj25
    shape: box
    size: [0.025, 0.034, 0.075]
    position: [0.486, -0.1265, 0.1375]
    yaw: -2.203
    on: table
    mass: 0.165
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj26
    shape: cylinder
    radius: 0.014
    height: 0.11
    position: [0.388, -0.256, 0.155]
    yaw: 1.909
    on: table
    mass: 0.09
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj27
    shape: cylinder
    radius: 0.0195
    height: 0.114
    position: [0.48, 0.3375, 0.157]
    yaw: 0.686
    on: table
    mass: 0.165
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj28
    shape: cylinder
    radius: 0.0185
    height: 0.093
    position: [0.4055, 0.159, 0.1465]
    yaw: 1.998
    on: table
    mass: 0.1
    color: [0.15, 0.65, 0.3, 1]
  - name: obj29
    shape: cylinder
    radius: 0.015
    height: 0.094
    position: [0.3535, -0.1965, 0.147]
    yaw: -1.798
    on: table
    mass: 0.18
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj30
    shape: box
    size: [0.029, 0.028, 0.091]
    position: [0.471, -0.308, 0.1455]
    yaw: 1.599
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
goal:
  - (holding ?arm red)
