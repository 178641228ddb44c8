# Table 1 with the baselines measured: the clutter problems of experiments/clutter.yaml (same scene seeds,
# planner seeds, limits), planned by HTAMP and by Ap1 (docs/baselines.md) on the same scenes. Ap2 is left
# out: within its budget it reaches no grasp in these scenes (results/baselines/README.md); add it to
# `planners` to measure it. `require` judges HTAMP, the planner listed first.
# `htamp sweep experiments/clutter_baselines.yaml --out DIR` (with DIR/scenes/ from results/htamp/clutter
# to plan the kept scenes); results/baselines/clutter_ap1 is its Ap1 half for N = 15-30.
name: clutter-baselines
timeout: 60
trials: 20
planner_seeds: [1, 2]
planners: [htamp, ap1]
execute: true
groups:
  - {label: clutter-15, clutter: {objects: 15, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}, require: 0.95}
  - {label: clutter-20, clutter: {objects: 20, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}, require: 0.95}
  - {label: clutter-25, clutter: {objects: 25, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}, require: 0.95}
  - {label: clutter-30, clutter: {objects: 30, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}, require: 0.95}
  - {label: clutter-35, clutter: {objects: 35, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}, require: 0.95}
  - {label: clutter-40, clutter: {objects: 40, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}, require: 0.95}
