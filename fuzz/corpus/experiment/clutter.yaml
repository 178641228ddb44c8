# The paper's cluttered-table problems (§8.2, Table 1 and 2): grasp the red target among N objects,
# side grasps only, N = 15 .. 40. Five generated scenes per size, each planned with two seeds and run in
# MuJoCo. `htamp sweep experiments/clutter.yaml --out results/htamp/clutter`
# require: the success rates measured in results/htamp/clutter (2026-12-15); clutter-30 and -40 had none.
name: clutter
timeout: 60
trials: 5
planner_seeds: [1, 2]
execute: true
groups:
  - {label: clutter-15, clutter: {objects: 15, seeds: [1, 2, 3, 4, 5]}, require: 0.9}
  - {label: clutter-20, clutter: {objects: 20, seeds: [1, 2, 3, 4, 5]}, require: 0.2}
  - {label: clutter-25, clutter: {objects: 25, seeds: [1, 2, 3, 4, 5]}, require: 0.2}
  - {label: clutter-30, clutter: {objects: 30, seeds: [1, 2, 3, 4, 5]}}
  - {label: clutter-35, clutter: {objects: 35, seeds: [1, 2, 3, 4, 5]}, require: 0.1}
  - {label: clutter-40, clutter: {objects: 40, seeds: [1, 2, 3, 4, 5]}}
