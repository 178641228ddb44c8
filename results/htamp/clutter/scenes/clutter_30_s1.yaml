name: clutter_30_s1
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 30 objects, side grasps only; seed 1."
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
    height: 0.102
    position: [0.389, -0.029, 0.151]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: box
    size: [0.032, 0.033, 0.109]
    position: [0.4545, 0.009, 0.1545]
    yaw: 0.525
    on: table
    mass: 0.135
    color: [0.9, 0.55, 0.2, 1]
  - name: obj02
    shape: box
    size: [0.026, 0.029, 0.088]
    position: [0.3995, 0.0425, 0.144]
    yaw: 1.422
    on: table
    mass: 0.1
    color: [0.9, 0.55, 0.2, 1]
    features: [small]
  - name: obj03
    shape: box
    size: [0.028, 0.033, 0.118]
    position: [0.3375, 0.0265, 0.159]
    yaw: 2.32
    on: table
    mass: 0.1
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj04
    shape: box
    size: [0.031, 0.031, 0.11]
    position: [0.3115, -0.035, 0.155]
    yaw: -3.066185307
    on: table
    mass: 0.16
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj05
    shape: cylinder
    radius: 0.0145
    height: 0.093
    position: [0.345, -0.0935, 0.1465]
    yaw: -2.168185307
    on: table
    mass: 0.07
    color: [0.2, 0.7, 0.75, 1]
    features: [small, light]
  - name: obj06
    shape: box
    size: [0.036, 0.032, 0.118]
    position: [0.4135, -0.1075, 0.159]
    yaw: -1.270185307
    on: table
    mass: 0.055
    color: [0.2, 0.7, 0.75, 1]
    features: [big, light]
  - name: obj07
    shape: box
    size: [0.027, 0.034, 0.115]
    position: [0.456, -0.0555, 0.1575]
    yaw: -0.3731853072
    on: table
    mass: 0.075
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj08
    shape: cylinder
    radius: 0.0165
    height: 0.078
    position: [0.4245, 0.4525, 0.139]
    yaw: 0.104
    on: table
    mass: 0.06
    color: [0.45, 0.3, 0.2, 1]
    features: [light]
  - name: obj09
    shape: cylinder
    radius: 0.0185
    height: 0.071
    position: [0.4935, -0.423, 0.1355]
    yaw: 0.661
    on: table
    mass: 0.1
    color: [0.2, 0.45, 0.85, 1]
  - name: obj10
    shape: box
    size: [0.036, 0.027, 0.061]
    position: [0.4845, 0.451, 0.1305]
    yaw: -2.917
    on: table
    mass: 0.195
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj11
    shape: cylinder
    radius: 0.018
    height: 0.075
    position: [0.4405, -0.417, 0.1375]
    yaw: -1.574
    on: table
    mass: 0.15
    color: [0.6, 0.6, 0.6, 1]
    features: [heavy]
  - name: obj12
    shape: cylinder
    radius: 0.0165
    height: 0.072
    position: [0.5185, 0.4155, 0.136]
    yaw: -1.358
    on: table
    mass: 0.15
    color: [0.9, 0.55, 0.2, 1]
    features: [heavy]
  - name: obj13
    shape: cylinder
    radius: 0.016
    height: 0.075
    position: [0.4255, -0.4585, 0.1375]
    yaw: -2.8
    on: table
    mass: 0.1
    color: [0.45, 0.3, 0.2, 1]
  - name: obj14
    shape: box
    size: [0.033, 0.031, 0.071]
    position: [0.4985, -0.1425, 0.1355]
    yaw: 1.846
    on: table
    mass: 0.055
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj15
    shape: cylinder
    radius: 0.016
    height: 0.106
    position: [0.471, -0.2215, 0.153]
    yaw: 2.837
    on: table
    mass: 0.085
    color: [0.2, 0.7, 0.75, 1]
  - name: obj16
    shape: cylinder
    radius: 0.018
    height: 0.115
    position: [0.3255, 0.305, 0.1575]
    yaw: 1.174
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj17
    shape: box
    size: [0.042, 0.037, 0.11]
    position: [0.397, -0.298, 0.155]
    yaw: 1.805
    on: table
    mass: 0.065
    color: [0.6, 0.6, 0.6, 1]
    features: [big, light]
  - name: obj18
    shape: cylinder
    radius: 0.0205
    height: 0.081
    position: [0.365, 0.1935, 0.1405]
    yaw: 2.956
    on: table
    mass: 0.11
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj19
    shape: box
    size: [0.031, 0.04, 0.067]
    position: [0.407, -0.235, 0.1335]
    yaw: 0.162
    on: table
    mass: 0.095
    color: [0.55, 0.35, 0.75, 1]
    features: [big]
  - name: obj20
    shape: box
    size: [0.041, 0.037, 0.075]
    position: [0.4035, -0.1685, 0.1375]
    yaw: 1.611
    on: table
    mass: 0.085
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj21
    shape: box
    size: [0.034, 0.041, 0.083]
    position: [0.4335, 0.1405, 0.1415]
    yaw: -0.538
    on: table
    mass: 0.06
    color: [0.55, 0.35, 0.75, 1]
    features: [big, light]
  - name: obj22
    shape: box
    size: [0.041, 0.026, 0.097]
    position: [0.487, 0.266, 0.1485]
    yaw: 0.951
    on: table
    mass: 0.155
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj23
    shape: cylinder
    radius: 0.014
    height: 0.084
    position: [0.4895, 0.053, 0.142]
    yaw: -0.778
    on: table
    mass: 0.195
    color: [0.9, 0.55, 0.2, 1]
    features: [small, heavy]
  - name: obj24
    shape: box
    size: [0.039, 0.027, 0.082]
    position: [0.4485, 0.3305, 0.141]
    yaw: 2.865
    on: table
    mass: 0.16
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj25
    shape: cylinder
    radius: 0.019
    height: 0.078
    position: [0.4125, 0.2565, 0.139]
    yaw: 2.327
    on: table
    mass: 0.11
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj26
    shape: cylinder
    radius: 0.0205
    height: 0.076
    position: [0.4115, 0.0855, 0.138]
    yaw: 3.117
    on: table
    mass: 0.14
    color: [0.9, 0.55, 0.2, 1]
    features: [big]
  - name: obj27
    shape: cylinder
    radius: 0.0155
    height: 0.114
    position: [0.265, 0.219, 0.157]
    yaw: -1.729
    on: table
    mass: 0.145
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj28
    shape: cylinder
    radius: 0.016
    height: 0.073
    position: [0.269, 0.2885, 0.1365]
    yaw: -1.516
    on: table
    mass: 0.165
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj29
    shape: box
    size: [0.028, 0.029, 0.088]
    position: [0.302, -0.334, 0.144]
    yaw: -0.701
    on: table
    mass: 0.055
    color: [0.9, 0.55, 0.2, 1]
    features: [small, light]
  - name: obj30
    shape: box
    size: [0.039, 0.026, 0.111]
    position: [0.4695, -0.335, 0.1555]
    yaw: 3.138
    on: table
    mass: 0.2
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
goal:
  - (holding ?arm red)
