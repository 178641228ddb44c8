# What CI checks on every change (tests/harness, CTest test harness_ci_sweep): scenes are planned by
# HTAMP and run in MuJoCo, each group must reach its success rate in physics, and a scene planned twice
# with the same seed must give the same plan (scene 1 is listed twice for that).
name: ci
timeout: 60
trials: 200
planner_seeds: [1]
execute: true
groups:
  - {label: pick-place, pick_place: {seeds: [1, 2, 3, 4, 5, 1]}, require: 1.0}
  # One cluttered table (15 objects, ring blockers carried away first; the witnessed scene, docs/clutter.md):
  # about 1 s of planning and 3 s in MuJoCo, judged by the full physics verdict. The clutter-25 scene of the
  # fast suite is a witness test (tests/tamp/clutter_witness_test.cpp).
  - {label: clutter-15, clutter: {objects: 15, seeds: [2]}, require: 1.0}
