name: clutter_30_s19_v8
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 19, variant 8."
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
    height: 0.109
    position: [0.418, -0.029, 0.1545]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.035, 0.028, 0.091]
    position: [0.49, -0.0045, 0.1455]
    yaw: 0.327
    on: table
    mass: 0.075
    color: [0.2, 0.7, 0.75, 1]
    features: [light]
  - name: obj02
    shape: box
    size: [0.031, 0.029, 0.118]
    position: [0.441, 0.0355, 0.159]
    yaw: 1.225
    on: table
    mass: 0.185
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj03
    shape: box
    size: [0.033, 0.032, 0.096]
    position: [0.3805, 0.032, 0.148]
    yaw: 2.123
    on: table
    mass: 0.125
    color: [0.45, 0.3, 0.2, 1]
  - name: obj04
    shape: cylinder
    radius: 0.015
    height: 0.1
    position: [0.348, -0.0205, 0.15]
    yaw: 3.02
    on: table
    mass: 0.1
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj05
    shape: box
    size: [0.026, 0.031, 0.117]
    position: [0.3665, -0.0795, 0.1585]
    yaw: -2.365185307
    on: table
    mass: 0.08
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj06
    shape: box
    size: [0.033, 0.026, 0.108]
    position: [0.4255, -0.1, 0.154]
    yaw: -1.468185307
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
  - name: obj07
    shape: cylinder
    radius: 0.0175
    height: 0.106
    position: [0.48, -0.0685, 0.153]
    yaw: -0.5701853072
    on: table
    mass: 0.07
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj08
    shape: cylinder
    radius: 0.015
    height: 0.072
    position: [0.486, 0.453, 0.136]
    yaw: 2.116
    on: table
    mass: 0.165
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj09
    shape: box
    size: [0.033, 0.04, 0.064]
    position: [0.456, -0.422, 0.132]
    yaw: -2.66
    on: table
    mass: 0.12
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj10
    shape: cylinder
    radius: 0.0155
    height: 0.068
    position: [0.461, 0.413, 0.134]
    yaw: 2.435
    on: table
    mass: 0.13
    color: [0.15, 0.65, 0.3, 1]
    features: [small]
  - name: obj11
    shape: box
    size: [0.028, 0.03, 0.072]
    position: [0.517, -0.418, 0.136]
    yaw: -2.848
    on: table
    mass: 0.11
    color: [0.55, 0.35, 0.75, 1]
    features: [small]
  - name: obj12
    shape: box
    size: [0.027, 0.029, 0.069]
    position: [0.416, 0.438, 0.1345]
    yaw: -2.979
    on: table
    mass: 0.11
    color: [0.95, 0.8, 0.15, 1]
    features: [small]
  - name: obj13
    shape: box
    size: [0.04, 0.028, 0.063]
    position: [0.5065, -0.4605, 0.1315]
    yaw: -3.117
    on: table
    mass: 0.2
    color: [0.45, 0.3, 0.2, 1]
    features: [big, heavy]
  - name: obj14
    shape: box
    size: [0.039, 0.039, 0.068]
    position: [0.3565, 0.3125, 0.134]
    yaw: -2.472
    on: table
    mass: 0.18
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj15
    shape: box
    size: [0.041, 0.036, 0.113]
    position: [0.4585, -0.2925, 0.1565]
    yaw: 1.118
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj16
    shape: cylinder
    radius: 0.0195
    height: 0.077
    position: [0.463, 0.1995, 0.1385]
    yaw: 0.55
    on: table
    mass: 0.08
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj17
    shape: cylinder
    radius: 0.014
    height: 0.11
    position: [0.5005, -0.1785, 0.155]
    yaw: -1.667
    on: table
    mass: 0.125
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj18
    shape: cylinder
    radius: 0.017
    height: 0.1
    position: [0.4115, 0.311, 0.15]
    yaw: -2.75
    on: table
    mass: 0.13
    color: [0.95, 0.8, 0.15, 1]
  - name: obj19
    shape: box
    size: [0.034, 0.034, 0.111]
    position: [0.4, 0.1655, 0.1555]
    yaw: 0.205
    on: table
    mass: 0.16
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj20
    shape: cylinder
    radius: 0.017
    height: 0.087
    position: [0.3115, -0.3045, 0.1435]
    yaw: -1.254
    on: table
    mass: 0.16
    color: [0.2, 0.7, 0.75, 1]
    features: [heavy]
  - name: obj21
    shape: cylinder
    radius: 0.0145
    height: 0.11
    position: [0.434, 0.126, 0.155]
    yaw: -1.148
    on: table
    mass: 0.195
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj22
    shape: box
    size: [0.041, 0.03, 0.068]
    position: [0.3535, 0.2335, 0.134]
    yaw: 2.255
    on: table
    mass: 0.195
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj23
    shape: box
    size: [0.038, 0.029, 0.068]
    position: [0.3705, -0.2715, 0.134]
    yaw: -2.6
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [big, light]
  - name: obj24
    shape: cylinder
    radius: 0.0165
    height: 0.087
    position: [0.3335, -0.239, 0.1435]
    yaw: -1.63
    on: table
    mass: 0.09
    color: [0.55, 0.35, 0.75, 1]
  - name: obj25
    shape: cylinder
    radius: 0.013
    height: 0.109
    position: [0.249, -0.3135, 0.1545]
    yaw: 2.771
    on: table
    mass: 0.145
    color: [0.6, 0.6, 0.6, 1]
    features: [small]
  - name: obj26
    shape: box
    size: [0.029, 0.039, 0.108]
    position: [0.4465, -0.2225, 0.154]
    yaw: 1.5
    on: table
    mass: 0.1
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj27
    shape: box
    size: [0.03, 0.033, 0.086]
    position: [0.4415, 0.2755, 0.143]
    yaw: 0.839
    on: table
    mass: 0.135
    color: [0.95, 0.8, 0.15, 1]
  - name: obj28
    shape: box
    size: [0.028, 0.033, 0.083]
    position: [0.488, 0.078, 0.1415]
    yaw: 0.025
    on: table
    mass: 0.07
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj29
    shape: box
    size: [0.027, 0.026, 0.102]
    position: [0.2505, 0.2315, 0.151]
    yaw: -1.025
    on: table
    mass: 0.105
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj30
    shape: box
    size: [0.038, 0.027, 0.119]
    position: [0.4515, -0.1645, 0.1595]
    yaw: -2.012
    on: table
    mass: 0.145
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
goal:
  - (holding ?arm red)
