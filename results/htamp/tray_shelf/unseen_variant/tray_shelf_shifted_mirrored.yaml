# Used by no config or test: tray_shelf_shifted.yaml mirrored left-right (every y negated, the arms'
# reachability regions swapped), made to measure the planner once on a variant it was never run on.
# The tray/shelf scene of the HTAMP paper's Fig. 1 (tray_shelf.yaml) with the objects shifted: A, B, H, I,
# the back wall behind them and the right arm's area 2 cm nearer the robot and 2 cm towards the middle, C
# 2 cm further out. Same objects and constraints; the planner must not depend on the exact coordinates.
# World frame = mjcf/yumi.xml's: x forward, y to the robot's left, table top at z = 0.1.
name: tray_shelf_shifted_mirrored
description: "HTAMP paper Fig. 1 with the objects shifted by 2 cm."

grasps: {top: true, side: true, side_heights: [0.5, 0.8], cylinder_side_directions: 8, top_offsets: [0, -1, 1]}

fixed:
  - name: tray
    type: tray
    position: [0.50, -0.42]
    size: [0.08, 0.12]          # outer; inner surface 0.06 x 0.10
    floor_thickness: 0.01
    wall_thickness: 0.01
    wall_height: 0.015
    capacity: 2
    color: [0.55, 0.55, 0.60, 1]
  - name: shelf
    type: shelf
    position: [0.62, -0.42]
    size: [0.12, 0.12, 0.216]   # depth, width, height (two 0.09 levels); entrance facing the robot (-x)
    board_thickness: 0.012
    levels: [shelf1, shelf2]    # bottom, top
    color: [0.60, 0.45, 0.30, 1]
  - name: back_wall
    type: box
    position: [0.545, 0.380]
    size: [0.02, 0.18, 0.15]
    color: [0.50, 0.50, 0.50, 1]

regions:
  - {name: middle, on: table, center: [0.40, -0.0], size: [0.05, 0.05], capacity: 1, stacking: false}
  - {name: table_left, on: table, center: [0.32, -0.38], size: [0.14, 0.16]}
  - {name: table_right, on: table, center: [0.34, 0.40], size: [0.14, 0.16]}

reachability:
  right:  [{name: acc_r, center: [0.50, -0.42], size: [0.06, 0.10]}]    # the tray's surface (shelf 2: see the tests)
  left: [{name: acc_l, center: [0.480, 0.380], size: [0.08, 0.10]}]   # where A, B, H, I stand
  both:  [{name: acc_m, center: [0.40, -0.0], size: [0.05, 0.05]}]

movable:
  - {name: A, shape: box, size: [0.044, 0.044, 0.08], position: [0.503, 0.410], mass: 0.15, features: [big, heavy], color: [0.85, 0.20, 0.20, 1]}
  - {name: B, shape: box, size: [0.036, 0.036, 0.065], position: [0.507, 0.340], mass: 0.06, features: [small, light], color: [0.20, 0.40, 0.85, 1]}
  - {name: I, shape: box, size: [0.04, 0.04, 0.13], position: [0.453, 0.410], mass: 0.12, features: [big], color: [0.95, 0.75, 0.10, 1]}
  - {name: H, shape: cylinder, radius: 0.02, height: 0.10, position: [0.463, 0.340], mass: 0.10, color: [0.30, 0.70, 0.30, 1]}
  - {name: C, shape: box, size: [0.04, 0.04, 0.06], position: [0.340, -0.360], mass: 0.08, color: [0.60, 0.30, 0.70, 1]}
  - {name: D, shape: box, size: [0.04, 0.04, 0.08], position: [0.40, -0.0], on: middle, mass: 0.10, color: [0.20, 0.70, 0.75, 1]}

goal:
  - (on-region A tray)
  - (on B A)
  - (on-region I tray)
  - (in-region C shelf2)
