# Clutter scenes no config of the repository uses: scene seeds 11-13 (the benchmark uses 1-10) for every N.
name: clutter-unseen
timeout: 60
trials: 200
planner_seeds: [1, 2]
execute: true
groups:
  - {label: clutter-15, clutter: {objects: 15, seeds: [11, 12, 13]}, require: 0.95}
  - {label: clutter-20, clutter: {objects: 20, seeds: [11, 12, 13]}, require: 0.95}
  - {label: clutter-25, clutter: {objects: 25, seeds: [11, 12, 13]}, require: 0.95}
  - {label: clutter-30, clutter: {objects: 30, seeds: [11, 12, 13]}, require: 0.95}
  - {label: clutter-35, clutter: {objects: 35, seeds: [11, 12, 13]}, require: 0.95}
  - {label: clutter-40, clutter: {objects: 40, seeds: [11, 12, 13]}, require: 0.95}
