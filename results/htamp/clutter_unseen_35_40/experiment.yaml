# Clutter scenes no config of the repository uses: N = 35 and 40, scene seeds 11-13 (the benchmark uses 1-10).
name: clutter-unseen-35-40
timeout: 60
trials: 20
planner_seeds: [1, 2]
execute: true
groups:
  - {label: clutter-35, clutter: {objects: 35, seeds: [11, 12, 13]}, require: 0.95}
  - {label: clutter-40, clutter: {objects: 40, seeds: [11, 12, 13]}, require: 0.95}
