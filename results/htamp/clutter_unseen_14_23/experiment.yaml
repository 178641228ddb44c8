# Clutter scenes no config of the repository uses: scene seeds 14-23 (the benchmark uses 1-10) for every N.
name: clutter-unseen-14-23
timeout: 60
trials: 200
planner_seeds: [1, 2]
execute: true
groups:
  - {label: clutter-15, clutter: {objects: 15, seeds: [14, 15, 16, 17, 18, 19, 20, 21, 22, 23]}, require: 0.95}
  - {label: clutter-20, clutter: {objects: 20, seeds: [14, 15, 16, 17, 18, 19, 20, 21, 22, 23]}, require: 0.95}
  - {label: clutter-25, clutter: {objects: 25, seeds: [14, 15, 16, 17, 18, 19, 20, 21, 22, 23]}, require: 0.95}
  - {label: clutter-30, clutter: {objects: 30, seeds: [14, 15, 16, 17, 18, 19, 20, 21, 22, 23]}, require: 0.95}
  - {label: clutter-35, clutter: {objects: 35, seeds: [14, 15, 16, 17, 18, 19, 20, 21, 22, 23]}, require: 0.95}
  - {label: clutter-40, clutter: {objects: 40, seeds: [14, 15, 16, 17, 18, 19, 20, 21, 22, 23]}, require: 0.95}
