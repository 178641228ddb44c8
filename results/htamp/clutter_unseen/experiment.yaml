name: clutter-unseen
timeout: 60
trials: 20
planner_seeds: [1]
execute: true
groups:
  - {label: clutter-20, clutter: {objects: 20, seeds: [21, 22, 23]}, require: 0.95}
  - {label: clutter-25, clutter: {objects: 25, seeds: [21, 22, 23]}, require: 0.95}
  - {label: clutter-30, clutter: {objects: 30, seeds: [21, 22, 23]}, require: 0.95}
  - {label: clutter-40, clutter: {objects: 40, seeds: [21, 22]}, require: 0.95}
