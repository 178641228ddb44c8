# What CI checks on every change (tests/harness, CTest test harness_ci_sweep): scenes are planned by
# HTAMP and run in MuJoCo, and each group must reach its success rate in physics.
name: ci
timeout: 60
trials: 5
planner_seeds: [1]
execute: true
groups:
  - {label: pick-place, pick_place: {seeds: [1, 2, 3, 4, 5]}, require: 1.0}
