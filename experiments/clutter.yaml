# The paper's cluttered-table problems (§8.2, Table 1 and 2): grasp the red target among N objects,
# side grasps only, N = 15 .. 40. Ten generated scenes per size — each the benchmark's witnessed scene
# (docs/clutter.md: a hybrid plan that solves it holds in MuJoCo) — each planned with two seeds, 60 s per
# run, and run in MuJoCo under the full verdict (goal holds, no collateral damage): 120 runs.
# `htamp sweep experiments/clutter.yaml --out results/htamp/clutter`
name: clutter
timeout: 60
trials: 200
planner_seeds: [1, 2]
execute: true
groups:
  - {label: clutter-15, clutter: {objects: 15, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}, require: 0.95}
  - {label: clutter-20, clutter: {objects: 20, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}, require: 0.95}
  - {label: clutter-25, clutter: {objects: 25, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}, require: 0.95}
  - {label: clutter-30, clutter: {objects: 30, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}, require: 0.95}
  - {label: clutter-35, clutter: {objects: 35, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}, require: 0.95}
  - {label: clutter-40, clutter: {objects: 40, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}, require: 0.95}
