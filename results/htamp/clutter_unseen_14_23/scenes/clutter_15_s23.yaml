name: clutter_15_s23
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 15 objects, side grasps only; seed 23."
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
    height: 0.107
    position: [0.393, -0.028, 0.1535]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.0185
    height: 0.104
    position: [0.4495, 0.004, 0.152]
    yaw: 0.517
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
  - name: obj02
    shape: cylinder
    radius: 0.0145
    height: 0.114
    position: [0.3935, 0.035, 0.157]
    yaw: 1.564
    on: table
    mass: 0.195
    color: [0.2, 0.45, 0.85, 1]
    features: [big, heavy]
  - name: obj03
    shape: cylinder
    radius: 0.0155
    height: 0.086
    position: [0.3425, 0.0015, 0.143]
    yaw: 2.611
    on: table
    mass: 0.135
    color: [0.2, 0.45, 0.85, 1]
  - name: obj04
    shape: box
    size: [0.033, 0.025, 0.101]
    position: [0.3385, -0.059, 0.1505]
    yaw: -2.625185307
    on: table
    mass: 0.175
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj05
    shape: box
    size: [0.029, 0.027, 0.117]
    position: [0.3925, -0.091, 0.1585]
    yaw: -1.578185307
    on: table
    mass: 0.075
    color: [0.95, 0.8, 0.15, 1]
    features: [big, light]
  - name: obj06
    shape: box
    size: [0.035, 0.035, 0.115]
    position: [0.4455, -0.0585, 0.1575]
    yaw: -0.5301853072
    on: table
    mass: 0.07
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj07
    shape: box
    size: [0.026, 0.039, 0.067]
    position: [0.4995, 0.419, 0.1335]
    yaw: 1.185
    on: table
    mass: 0.105
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj08
    shape: box
    size: [0.029, 0.035, 0.076]
    position: [0.512, -0.4475, 0.138]
    yaw: -1.513
    on: table
    mass: 0.115
    color: [0.2, 0.7, 0.75, 1]
  - name: obj09
    shape: box
    size: [0.035, 0.04, 0.078]
    position: [0.436, 0.443, 0.139]
    yaw: -1.786
    on: table
    mass: 0.06
    color: [0.15, 0.65, 0.3, 1]
    features: [big, light]
  - name: obj10
    shape: cylinder
    radius: 0.0165
    height: 0.061
    position: [0.4245, -0.419, 0.1305]
    yaw: 1.163
    on: table
    mass: 0.075
    color: [0.45, 0.3, 0.2, 1]
    features: [small, light]
  - name: obj11
    shape: cylinder
    radius: 0.0145
    height: 0.114
    position: [0.292, -0.238, 0.157]
    yaw: 3.014
    on: table
    mass: 0.06
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj12
    shape: box
    size: [0.029, 0.028, 0.11]
    position: [0.4155, 0.1935, 0.155]
    yaw: 1.856
    on: table
    mass: 0.15
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj13
    shape: cylinder
    radius: 0.0125
    height: 0.076
    position: [0.433, -0.215, 0.138]
    yaw: 0.108
    on: table
    mass: 0.175
    color: [0.6, 0.6, 0.6, 1]
    features: [small, heavy]
  - name: obj14
    shape: cylinder
    radius: 0.0185
    height: 0.076
    position: [0.257, 0.2245, 0.138]
    yaw: 2.712
    on: table
    mass: 0.05
    color: [0.15, 0.65, 0.3, 1]
    features: [light]
  - name: obj15
    shape: box
    size: [0.03, 0.026, 0.085]
    position: [0.358, -0.2605, 0.1425]
    yaw: 3.109
    on: table
    mass: 0.095
    color: [0.2, 0.7, 0.75, 1]
    features: [small]
goal:
  - (holding ?arm red)
