# Table 1 with the baselines measured: the clutter problems of experiments/clutter.yaml (same scene seeds,
# planner seeds, limits), planned by HTAMP, Ap1 and Ap2 (docs/baselines.md) on the same scenes. `require`
# judges HTAMP, the planner listed first.
# `htamp sweep experiments/clutter_baselines.yaml --out DIR` (with DIR/scenes/ from results/htamp/clutter
# to plan the kept scenes; about 80 minutes on 2 cores with --jobs 2, Ap2's runs 35-60 s each).
# results/baselines/table1 is its report, assembled from one sweep per planner with these settings.
name: clutter-baselines
timeout: 60
trials: 20
planner_seeds: [1, 2]
planners: [htamp, ap1, ap2]
execute: true
groups:
  - {label: clutter-15, clutter: {objects: 15, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}, require: 0.95}
  - {label: clutter-20, clutter: {objects: 20, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}, require: 0.95}
  - {label: clutter-25, clutter: {objects: 25, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}, require: 0.95}
  - {label: clutter-30, clutter: {objects: 30, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}, require: 0.95}
  - {label: clutter-35, clutter: {objects: 35, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}, require: 0.95}
  - {label: clutter-40, clutter: {objects: 40, seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}, require: 0.95}
