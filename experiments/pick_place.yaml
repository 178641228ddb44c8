# One object to a goal region beside a bystander (sim/pick_place.h), 20 scenes, planned by HTAMP and run in
# MuJoCo. `htamp sweep experiments/pick_place.yaml --out results/htamp/pick_place`
name: pick-place
timeout: 60
trials: 200
planner_seeds: [1]
execute: true
groups:
  - {label: pick-place, pick_place: {seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]}, require: 1.0}
