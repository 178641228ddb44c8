name: clutter_30_s12
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 12."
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
    height: 0.105
    position: [0.396, 0.012, 0.1525]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.026, 0.029, 0.11]
    position: [0.441, 0.062, 0.155]
    yaw: 0.84
    on: table
    mass: 0.095
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj02
    shape: cylinder
    radius: 0.015
    height: 0.091
    position: [0.384, 0.084, 0.1455]
    yaw: 1.737
    on: table
    mass: 0.165
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj03
    shape: cylinder
    radius: 0.017
    height: 0.108
    position: [0.333, 0.047, 0.154]
    yaw: 2.635
    on: table
    mass: 0.06
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj04
    shape: cylinder
    radius: 0.0155
    height: 0.09
    position: [0.327, -0.0165, 0.145]
    yaw: -2.751185307
    on: table
    mass: 0.18
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj05
    shape: box
    size: [0.028, 0.035, 0.097]
    position: [0.3765, -0.0555, 0.1485]
    yaw: -1.853185307
    on: table
    mass: 0.175
    color: [0.55, 0.35, 0.75, 1]
    features: [heavy]
  - name: obj06
    shape: box
    size: [0.032, 0.03, 0.112]
    position: [0.439, -0.049, 0.156]
    yaw: -0.9551853072
    on: table
    mass: 0.11
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj07
    shape: box
    size: [0.031, 0.027, 0.089]
    position: [0.471, 0.0075, 0.1445]
    yaw: -0.05818530718
    on: table
    mass: 0.13
    color: [0.55, 0.35, 0.75, 1]
  - name: obj08
    shape: cylinder
    radius: 0.013
    height: 0.072
    position: [0.525, 0.431, 0.136]
    yaw: 2.39
    on: table
    mass: 0.18
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj09
    shape: cylinder
    radius: 0.0135
    height: 0.066
    position: [0.51, -0.4585, 0.133]
    yaw: -0.153
    on: table
    mass: 0.17
    color: [0.2, 0.7, 0.75, 1]
    features: [small, heavy]
  - name: obj10
    shape: box
    size: [0.038, 0.04, 0.074]
    position: [0.437, 0.425, 0.137]
    yaw: -1.264
    on: table
    mass: 0.055
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj11
    shape: cylinder
    radius: 0.0155
    height: 0.069
    position: [0.4355, -0.4315, 0.1345]
    yaw: 3.086
    on: table
    mass: 0.085
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj12
    shape: cylinder
    radius: 0.0155
    height: 0.067
    position: [0.4855, 0.4435, 0.1335]
    yaw: -2.038
    on: table
    mass: 0.06
    color: [0.55, 0.35, 0.75, 1]
    features: [small, light]
  - name: obj13
    shape: cylinder
    radius: 0.0135
    height: 0.072
    position: [0.476, -0.418, 0.136]
    yaw: 0.047
    on: table
    mass: 0.125
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj14
    shape: box
    size: [0.027, 0.039, 0.086]
    position: [0.4935, 0.3145, 0.143]
    yaw: 2.426
    on: table
    mass: 0.135
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj15
    shape: box
    size: [0.037, 0.027, 0.097]
    position: [0.25, -0.3235, 0.1485]
    yaw: -1.219
    on: table
    mass: 0.15
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj16
    shape: box
    size: [0.028, 0.03, 0.065]
    position: [0.3165, 0.2, 0.1325]
    yaw: 0.428
    on: table
    mass: 0.14
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj17
    shape: cylinder
    radius: 0.014
    height: 0.099
    position: [0.278, -0.135, 0.1495]
    yaw: 2.95
    on: table
    mass: 0.075
    color: [0.6, 0.6, 0.6, 1]
    features: [small, light]
  - name: obj18
    shape: cylinder
    radius: 0.0135
    height: 0.102
    position: [0.3455, 0.315, 0.151]
    yaw: 0.036
    on: table
    mass: 0.13
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj19
    shape: box
    size: [0.031, 0.034, 0.117]
    position: [0.243, -0.1765, 0.1585]
    yaw: 2.896
    on: table
    mass: 0.1
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
  - name: obj20
    shape: box
    size: [0.042, 0.031, 0.117]
    position: [0.3385, 0.2545, 0.1585]
    yaw: 1.65
    on: table
    mass: 0.13
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj21
    shape: cylinder
    radius: 0.0185
    height: 0.068
    position: [0.4465, -0.307, 0.134]
    yaw: -0.919
    on: table
    mass: 0.185
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj22
    shape: cylinder
    radius: 0.016
    height: 0.12
    position: [0.4075, 0.312, 0.16]
    yaw: 0.784
    on: table
    mass: 0.195
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj23
    shape: cylinder
    radius: 0.0135
    height: 0.079
    position: [0.407, -0.336, 0.1395]
    yaw: 2.475
    on: table
    mass: 0.15
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj24
    shape: cylinder
    radius: 0.0185
    height: 0.111
    position: [0.43, -0.185, 0.1555]
    yaw: 0.395
    on: table
    mass: 0.095
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj25
    shape: cylinder
    radius: 0.02
    height: 0.076
    position: [0.3655, 0.201, 0.138]
    yaw: -2.618
    on: table
    mass: 0.165
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj26
    shape: cylinder
    radius: 0.0205
    height: 0.103
    position: [0.452, -0.104, 0.1515]
    yaw: 1.9
    on: table
    mass: 0.17
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj27
    shape: box
    size: [0.041, 0.026, 0.096]
    position: [0.493, 0.106, 0.148]
    yaw: 2.742
    on: table
    mass: 0.11
    color: [0.95, 0.8, 0.15, 1]
    features: [big]
  - name: obj28
    shape: cylinder
    radius: 0.019
    height: 0.07
    position: [0.439, 0.2595, 0.135]
    yaw: -2.775
    on: table
    mass: 0.175
    color: [0.9, 0.55, 0.2, 1]
    features: [big, heavy]
  - name: obj29
    shape: box
    size: [0.034, 0.035, 0.114]
    position: [0.436, 0.1555, 0.157]
    yaw: 1.208
    on: table
    mass: 0.07
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj30
    shape: box
    size: [0.027, 0.03, 0.099]
    position: [0.495, -0.288, 0.1495]
    yaw: -0.327
    on: table
    mass: 0.085
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
goal:
  - (holding ?arm red)
