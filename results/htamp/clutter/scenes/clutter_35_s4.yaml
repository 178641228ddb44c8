name: clutter_35_s4
description: "Cluttered table (HTAMP paper, section 8): hold the red target among 35 objects, side grasps only; seed 4."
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
    height: 0.108
    position: [0.414, 0.002, 0.154]
    yaw: 0
    on: table
    mass: 0.1
    color: [0.9, 0.05, 0.05, 1]
  - name: obj01
    shape: cylinder
    radius: 0.016
    height: 0.106
    position: [0.491, 0.0315, 0.153]
    yaw: 0.364
    on: table
    mass: 0.085
    color: [0.2, 0.45, 0.85, 1]
  - name: obj02
    shape: cylinder
    radius: 0.0165
    height: 0.09
    position: [0.438, 0.077, 0.145]
    yaw: 1.262
    on: table
    mass: 0.13
    color: [0.2, 0.7, 0.75, 1]
  - name: obj03
    shape: box
    size: [0.028, 0.032, 0.099]
    position: [0.373, 0.064, 0.1495]
    yaw: 2.16
    on: table
    mass: 0.125
    color: [0.6, 0.6, 0.6, 1]
  - name: obj04
    shape: box
    size: [0.035, 0.035, 0.108]
    position: [0.3375, 0.0085, 0.154]
    yaw: 3.057
    on: table
    mass: 0.165
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj05
    shape: box
    size: [0.03, 0.034, 0.113]
    position: [0.363, -0.052, 0.1565]
    yaw: -2.328185307
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj06
    shape: box
    size: [0.033, 0.026, 0.089]
    position: [0.425, -0.076, 0.1445]
    yaw: -1.431185307
    on: table
    mass: 0.135
    color: [0.45, 0.3, 0.2, 1]
  - name: obj07
    shape: cylinder
    radius: 0.013
    height: 0.087
    position: [0.4805, -0.037, 0.1435]
    yaw: -0.5331853072
    on: table
    mass: 0.1
    color: [0.2, 0.45, 0.85, 1]
    features: [small]
  - name: obj08
    shape: cylinder
    radius: 0.0165
    height: 0.08
    position: [0.46, 0.435, 0.14]
    yaw: -1.504
    on: table
    mass: 0.175
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj09
    shape: cylinder
    radius: 0.0165
    height: 0.075
    position: [0.5205, -0.454, 0.1375]
    yaw: 0.683
    on: table
    mass: 0.135
    color: [0.95, 0.8, 0.15, 1]
  - name: obj10
    shape: cylinder
    radius: 0.0155
    height: 0.06
    position: [0.52, 0.44, 0.13]
    yaw: 2.672
    on: table
    mass: 0.18
    color: [0.55, 0.35, 0.75, 1]
    features: [small, heavy]
  - name: obj11
    shape: cylinder
    radius: 0.0165
    height: 0.072
    position: [0.4675, -0.4115, 0.136]
    yaw: -2.547
    on: table
    mass: 0.055
    color: [0.55, 0.35, 0.75, 1]
    features: [light]
  - name: obj12
    shape: box
    size: [0.028, 0.041, 0.074]
    position: [0.4175, 0.4165, 0.137]
    yaw: -0.053
    on: table
    mass: 0.125
    color: [0.45, 0.3, 0.2, 1]
    features: [big]
  - name: obj13
    shape: cylinder
    radius: 0.0205
    height: 0.066
    position: [0.4295, -0.4415, 0.133]
    yaw: 2.654
    on: table
    mass: 0.19
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj14
    shape: cylinder
    radius: 0.0165
    height: 0.091
    position: [0.4215, -0.262, 0.1455]
    yaw: -0.506
    on: table
    mass: 0.185
    color: [0.2, 0.45, 0.85, 1]
    features: [heavy]
  - name: obj15
    shape: box
    size: [0.026, 0.041, 0.117]
    position: [0.3465, -0.2785, 0.1585]
    yaw: 1.942
    on: table
    mass: 0.155
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj16
    shape: box
    size: [0.027, 0.035, 0.102]
    position: [0.4885, 0.295, 0.151]
    yaw: -1.46
    on: table
    mass: 0.11
    color: [0.95, 0.8, 0.15, 1]
  - name: obj17
    shape: box
    size: [0.03, 0.037, 0.087]
    position: [0.361, -0.3355, 0.1435]
    yaw: -1.839
    on: table
    mass: 0.155
    color: [0.95, 0.8, 0.15, 1]
    features: [heavy]
  - name: obj18
    shape: cylinder
    radius: 0.013
    height: 0.089
    position: [0.368, -0.1825, 0.1445]
    yaw: -2.722
    on: table
    mass: 0.07
    color: [0.9, 0.55, 0.2, 1]
    features: [small, light]
  - name: obj19
    shape: cylinder
    radius: 0.0145
    height: 0.12
    position: [0.4735, -0.0745, 0.16]
    yaw: -0.586
    on: table
    mass: 0.08
    color: [0.9, 0.55, 0.2, 1]
    features: [big, light]
  - name: obj20
    shape: box
    size: [0.036, 0.041, 0.085]
    position: [0.438, -0.21, 0.1425]
    yaw: -3.043
    on: table
    mass: 0.18
    color: [0.55, 0.35, 0.75, 1]
    features: [big, heavy]
  - name: obj21
    shape: cylinder
    radius: 0.013
    height: 0.079
    position: [0.443, 0.276, 0.1395]
    yaw: -2.482
    on: table
    mass: 0.175
    color: [0.95, 0.8, 0.15, 1]
    features: [small, heavy]
  - name: obj22
    shape: cylinder
    radius: 0.02
    height: 0.089
    position: [0.2645, 0.2925, 0.1445]
    yaw: 0.566
    on: table
    mass: 0.185
    color: [0.95, 0.8, 0.15, 1]
    features: [big, heavy]
  - name: obj23
    shape: box
    size: [0.037, 0.029, 0.115]
    position: [0.4785, -0.299, 0.1575]
    yaw: -1.418
    on: table
    mass: 0.085
    color: [0.2, 0.45, 0.85, 1]
    features: [big]
  - name: obj24
    shape: box
    size: [0.038, 0.032, 0.084]
    position: [0.4525, 0.1225, 0.142]
    yaw: -1.736
    on: table
    mass: 0.135
    color: [0.2, 0.7, 0.75, 1]
    features: [big]
  - name: obj25
    shape: box
    size: [0.033, 0.036, 0.085]
    position: [0.496, 0.1695, 0.1425]
    yaw: -0.264
    on: table
    mass: 0.125
    color: [0.9, 0.55, 0.2, 1]
  - name: obj26
    shape: cylinder
    radius: 0.013
    height: 0.111
    position: [0.4525, -0.147, 0.1555]
    yaw: 0.578
    on: table
    mass: 0.185
    color: [0.6, 0.6, 0.6, 1]
    features: [big, heavy]
  - name: obj27
    shape: box
    size: [0.04, 0.04, 0.115]
    position: [0.3355, 0.2905, 0.1575]
    yaw: 1.763
    on: table
    mass: 0.17
    color: [0.15, 0.65, 0.3, 1]
    features: [big, heavy]
  - name: obj28
    shape: cylinder
    radius: 0.0165
    height: 0.106
    position: [0.289, -0.3175, 0.153]
    yaw: 1.555
    on: table
    mass: 0.15
    color: [0.15, 0.65, 0.3, 1]
    features: [heavy]
  - name: obj29
    shape: cylinder
    radius: 0.017
    height: 0.111
    position: [0.4235, 0.2385, 0.1555]
    yaw: -1.797
    on: table
    mass: 0.175
    color: [0.2, 0.7, 0.75, 1]
    features: [big, heavy]
  - name: obj30
    shape: box
    size: [0.04, 0.04, 0.072]
    position: [0.4965, -0.177, 0.136]
    yaw: -1.503
    on: table
    mass: 0.09
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj31
    shape: cylinder
    radius: 0.018
    height: 0.101
    position: [0.403, 0.181, 0.1505]
    yaw: 1.187
    on: table
    mass: 0.135
    color: [0.15, 0.65, 0.3, 1]
  - name: obj32
    shape: box
    size: [0.041, 0.037, 0.086]
    position: [0.3905, 0.314, 0.143]
    yaw: -3.033
    on: table
    mass: 0.11
    color: [0.6, 0.6, 0.6, 1]
    features: [big]
  - name: obj33
    shape: box
    size: [0.028, 0.037, 0.093]
    position: [0.318, -0.235, 0.1465]
    yaw: 2.506
    on: table
    mass: 0.105
    color: [0.2, 0.45, 0.85, 1]
  - name: obj34
    shape: box
    size: [0.029, 0.026, 0.069]
    position: [0.3105, 0.3425, 0.1345]
    yaw: 1.342
    on: table
    mass: 0.185
    color: [0.2, 0.45, 0.85, 1]
    features: [small, heavy]
  - name: obj35
    shape: box
    size: [0.041, 0.034, 0.101]
    position: [0.423, -0.319, 0.1505]
    yaw: 1.956
    on: table
    mass: 0.14
    color: [0.15, 0.65, 0.3, 1]
    features: [big]
goal:
  - (holding ?arm red)
