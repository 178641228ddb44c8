# The motivating example of the HTAMP paper (Akbari, Lagriffoul, Rosell, section 1.1, Fig. 1):
# put A, B and I on the tray and C inside shelf 2, with the YuMi's two arms.
#
# The constraints, each made real by the geometry below and proven by tests/scene/tray_shelf_test.cpp:
#  - A, B, I and H stand on the right, out of the left arm's reach (no IK for any grasp); the tray and the
#    shelf stand on the left, out of the right arm's reach: every goal object must change hands.
#  - The only place both arms share is the small middle region; it fits exactly one object, nothing may be
#    stacked on it, and D occupies it at the start.
#  - The tray's surface has room for exactly two of the objects' footprints (capacity 2); stacking is
#    allowed there: B (small, light) may go on A (big, heavy), not the other way round.
#  - Shelf 2 (the upper level) opens towards the robot over the tray: with I (tall) on the tray no
#    collision-free configuration places C in shelf 2, so C must go first.
#  - I stands right in front of A and H right in front of B, against a fixed back wall: every grasp of A
#    and of B collides until I (for A) and H (for B) are moved.
#  - Top grasps of C cannot put it into shelf 2 (the hand hits the shelf's top board); side grasps can.
# World frame = mjcf/yumi.xml's: x forward, y to the robot's left, table top at z = 0.1.
name: tray_shelf
description: "HTAMP paper Fig. 1: A, B and I onto the tray, C into shelf 2; both arms must collaborate."

# Shifted top grasps (docs/problem-format.md): A lowered beside the taller I in the tray with the hand's
# body over the tray's wall instead of over I.
grasps: {top: true, side: true, side_heights: [0.5, 0.8], cylinder_side_directions: 8, top_offsets: [0, -1, 1]}

fixed:
  - name: tray
    type: tray
    position: [0.50, 0.42]
    size: [0.08, 0.12]          # outer; inner surface 0.06 x 0.10
    floor_thickness: 0.01
    wall_thickness: 0.01
    wall_height: 0.015
    capacity: 2
    color: [0.55, 0.55, 0.60, 1]
  - name: shelf
    type: shelf
    position: [0.62, 0.42]
    size: [0.12, 0.12, 0.216]   # depth, width, height (two 0.09 levels); entrance facing the robot (-x)
    board_thickness: 0.012
    levels: [shelf1, shelf2]    # bottom, top
    color: [0.60, 0.45, 0.30, 1]
  - name: back_wall
    type: box
    position: [0.565, -0.40]
    size: [0.02, 0.18, 0.15]
    color: [0.50, 0.50, 0.50, 1]

regions:
  - {name: middle, on: table, center: [0.40, 0.0], size: [0.05, 0.05], capacity: 1, stacking: false}
  - {name: table_left, on: table, center: [0.32, 0.38], size: [0.14, 0.16]}
  - {name: table_right, on: table, center: [0.34, -0.40], size: [0.14, 0.16]}

reachability:
  left:  [{name: acc_l, center: [0.50, 0.42], size: [0.06, 0.10]}]    # the tray's surface (shelf 2: see the tests)
  right: [{name: acc_r, center: [0.50, -0.40], size: [0.08, 0.10]}]   # where A, B, H, I stand
  both:  [{name: acc_m, center: [0.40, 0.0], size: [0.05, 0.05]}]

movable:
  - {name: A, shape: box, size: [0.044, 0.044, 0.08], position: [0.523, -0.43], mass: 0.15, features: [big, heavy], color: [0.85, 0.20, 0.20, 1]}
  - {name: B, shape: box, size: [0.036, 0.036, 0.065], position: [0.527, -0.36], mass: 0.06, features: [small, light], color: [0.20, 0.40, 0.85, 1]}
  - {name: I, shape: box, size: [0.04, 0.04, 0.13], position: [0.473, -0.43], mass: 0.12, features: [big], color: [0.95, 0.75, 0.10, 1]}
  - {name: H, shape: cylinder, radius: 0.02, height: 0.10, position: [0.483, -0.36], mass: 0.10, color: [0.30, 0.70, 0.30, 1]}
  - {name: C, shape: box, size: [0.04, 0.04, 0.06], position: [0.32, 0.36], mass: 0.08, color: [0.60, 0.30, 0.70, 1]}
  - {name: D, shape: box, size: [0.04, 0.04, 0.08], position: [0.40, 0.0], on: middle, mass: 0.10, color: [0.20, 0.70, 0.75, 1]}

goal:
  - (on-region A tray)
  - (on B A)
  - (on-region I tray)
  - (in-region C shelf2)
