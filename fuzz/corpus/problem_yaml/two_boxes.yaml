# The smallest stacking task: put B on top of A (the paper's Stack action), both on the table in front of
# the right arm. tests/tamp/stacking_test.cpp solves it and checks the physics verdict.
name: two_boxes
description: "Stack B (small, light) onto A (big, heavy)."

grasps: {top: true, side: true, side_heights: [0.5]}

movable:
  - {name: A, shape: box, size: [0.044, 0.044, 0.06], position: [0.42, -0.12], mass: 0.15, features: [big, heavy], color: [0.85, 0.20, 0.20, 1]}
  - {name: B, shape: box, size: [0.036, 0.036, 0.05], position: [0.40, -0.30], mass: 0.06, features: [small, light], color: [0.20, 0.40, 0.85, 1]}

goal:
  - (on B A)
