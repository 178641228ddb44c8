# The constrained scene of the paper's Fig. 1 (§3, §8.2): A, B and I onto the tray, C into shelf 2, both
# arms, a one-object middle region, I and H in the way. The paper reports a 33-action plan and 96 %
# success over 30 runs. `htamp sweep experiments/tray_shelf.yaml --out results/htamp/tray_shelf`
name: tray-shelf
timeout: 60
trials: 5
planner_seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
execute: true
groups:
  - {label: tray-shelf, file: ../domains/tray_shelf/tray_shelf.yaml}
