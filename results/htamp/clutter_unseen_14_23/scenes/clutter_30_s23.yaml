name: clutter_30_s23_v1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 23, variant 1."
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
    radius: 0.0185
    height: 0.108
    position: [0.392, 0.016, 0.154]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.032, 0.027, 0.086]
    position: [0.456, 0.041, 0.143]
    yaw: 0.371
    on: table
    mass: 0.1
    color: [0.6, 0.6, 0.6, 1]
  - name: obj02
    shape: box
    size: [0.028, 0.033, 0.114]
    position: [0.413, 0.083, 0.157]
    yaw: 1.268
    on: table
    mass: 0.155
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj03
    shape: box
    size: [0.035, 0.03, 0.092]
    position: [0.351, 0.0765, 0.146]
    yaw: 2.166
    on: table
    mass: 0.115
    color: [0.2, 0.45, 0.85, 1]
  - name: obj04
    shape: cylinder
    radius: 0.0135
    height: 0.09
    position: [0.322, 0.0215, 0.145]
    yaw: 3.064
    on: table
    mass: 0.075
    color: [0.15, 0.65, 0.3, 1]
    features: [small, light]
  - name: obj05
    shape: cylinder
    radius: 0.0125
    height: 0.116
    position: [0.3475, -0.0315, 0.158]
    yaw: -2.322185307
    on: table
    mass: 0.19
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj06
    shape: cylinder
    radius: 0.014
    height: 0.087
    position: [0.402, -0.0505, 0.1435]
    yaw: -1.424185307
    on: table
    mass: 0.195
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj07
    shape: box
    size: [0.027, 0.034, 0.093]
    position: [0.45, -0.018, 0.1465]
    yaw: -0.5271853072
    on: table
    mass: 0.115
    color: [0.2, 0.7, 0.75, 1]
  - name: obj08
    shape: cylinder
    radius: 0.0165
    height: 0.065
    position: [0.4235, 0.417, 0.1325]
    yaw: 0.834
    on: table
    mass: 0.12
    color: [0.45, 0.3, 0.2, 1]
    features: [small]
  - name: obj09
    shape: cylinder
    radius: 0.02
    height: 0.072
    position: [0.4695, -0.4335, 0.136]
    yaw: -0.155
    on: table
    mass: 0.1
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj10
    shape: cylinder
    radius: 0.0135
    height: 0.07
    position: [0.4965, 0.4445, 0.135]
    yaw: -2.857
    on: table
    mass: 0.2
    color: [0.15, 0.65, 0.3, 1]
    features: [small, heavy]
  - name: obj11
    shape: cylinder
    radius: 0.019
    height: 0.073
    position: [0.5195, -0.4285, 0.1365]
    yaw: -1.253
    on: table
    mass: 0.165
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj12
    shape: cylinder
    radius: 0.0195
    height: 0.073
    position: [0.454, 0.454, 0.1365]
    yaw: 0.327
    on: table
    mass: 0.195
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj13
    shape: cylinder
    radius: 0.0165
    height: 0.062
    position: [0.4285, -0.4115, 0.131]
    yaw: 0.538
    on: table
    mass: 0.13
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
  - name: obj14
    shape: box
    size: [0.042, 0.039, 0.103]
    position: [0.4005, 0.287, 0.1515]
    yaw: 2.202
    on: table
    mass: 0.055
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj15
    shape: box
    size: [0.032, 0.039, 0.099]
    position: [0.467, -0.0935, 0.1495]
    yaw: 2.85
    on: table
    mass: 0.155
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj16
    shape: box
    size: [0.031, 0.036, 0.105]
    position: [0.271, -0.254, 0.1525]
    yaw: -0.817
    on: table
    mass: 0.07
    color: [0.95, 0.8, 0.15, 1]
    features: [light]
  - name: obj17
    shape: cylinder
    radius: 0.016
    height: 0.097
    position: [0.384, -0.0955, 0.1485]
    yaw: 2.218
    on: table
    mass: 0.165
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj18
    shape: cylinder
    radius: 0.0135
    height: 0.076
    position: [0.299, -0.3125, 0.138]
    yaw: 2.385
    on: table
    mass: 0.18
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj19
    shape: box
    size: [0.03, 0.039, 0.116]
    position: [0.385, -0.171, 0.158]
    yaw: 2.111
    on: table
    mass: 0.055
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj20
    shape: box
    size: [0.025, 0.039, 0.066]
    position: [0.415, -0.271, 0.133]
    yaw: 0.352
    on: table
    mass: 0.14
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj21
    shape: box
    size: [0.026, 0.041, 0.07]
    position: [0.4715, 0.254, 0.135]
    yaw: -0.513
    on: table
    mass: 0.085
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj22
    shape: cylinder
    radius: 0.0205
    height: 0.096
    position: [0.3365, -0.286, 0.148]
    yaw: 2.891
    on: table
    mass: 0.14
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj23
    shape: cylinder
    radius: 0.0125
    height: 0.117
    position: [0.3235, 0.288, 0.1585]
    yaw: -0.314
    on: table
    mass: 0.16
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj24
    shape: box
    size: [0.03, 0.036, 0.085]
    position: [0.497, 0.1855, 0.1425]
    yaw: 1.768
    on: table
    mass: 0.16
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj25
    shape: box
    size: [0.033, 0.035, 0.12]
    position: [0.4105, 0.196, 0.16]
    yaw: 1.428
    on: table
    mass: 0.055
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj26
    shape: box
    size: [0.032, 0.036, 0.076]
    position: [0.4445, -0.1725, 0.138]
    yaw: 1.512
    on: table
    mass: 0.18
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj27
    shape: cylinder
    radius: 0.015
    height: 0.094
    position: [0.3365, -0.195, 0.147]
    yaw: -3.013
    on: table
    mass: 0.095
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj28
    shape: box
    size: [0.032, 0.029, 0.066]
    position: [0.501, -0.282, 0.133]
    yaw: -1.745
    on: table
    mass: 0.095
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj29
    shape: box
    size: [0.041, 0.03, 0.072]
    position: [0.4755, 0.336, 0.136]
    yaw: 2.868
    on: table
    mass: 0.145
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj30
    shape: box
    size: [0.038, 0.03, 0.116]
    position: [0.3445, 0.222, 0.158]
    yaw: -2.942
    on: table
    mass: 0.085
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
goal:
  - (holding ?arm red)
