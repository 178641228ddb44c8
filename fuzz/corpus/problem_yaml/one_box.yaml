# A box already inside its goal region, a cylinder beside it: a plan that only waits meets the goal.
# The table restates mjcf/yumi.xml's (top at z = 0.1, x 0.16 .. 0.76, y -0.5 .. 0.5).
name: one_box
table: {center: [0.46, 0.0], size: [0.6, 1.0], top_z: 0.1, thickness: 0.1}
regions:
  - {name: goal, center: [0.40, -0.10], size: [0.12, 0.12]}
movable:
  - {name: a, size: [0.035, 0.035, 0.07], position: [0.40, -0.10], mass: 0.1, color: [0.85, 0.15, 0.15, 1]}
  - {name: b, shape: cylinder, radius: 0.02, height: 0.08, position: [0.45, 0.15], color: [0.2, 0.35, 0.85, 1]}
goal:
  - (on-region a goal)
