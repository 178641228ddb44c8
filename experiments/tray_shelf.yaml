# The constrained scene of the paper's Fig. 1 (§3, §8.2): A, B and I onto the tray, C into shelf 2, both
# arms, a one-object middle region, I and H in the way; and two variants with the same constraints: mirrored
# left-right (the arms swap roles) and with the objects shifted by 2 cm. The paper reports a 33-action plan
# and 96 % success over 30 runs; the target here is 90 % in MuJoCo open-loop under the full verdict (the
# monitored runs are reported beside, in the report's "Open loop and monitored" table).
# `htamp sweep experiments/tray_shelf.yaml --out results/htamp/tray_shelf`
name: tray-shelf
timeout: 60
trials: 200
planner_seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
execute: true
monitor: true     # each plan also runs with execution monitoring; the success rates stay open-loop
groups:
  - {label: tray-shelf, file: ../domains/tray_shelf/tray_shelf.yaml, require: 0.9}
  - {label: tray-shelf-mirrored, file: ../domains/tray_shelf/tray_shelf_mirrored.yaml, require: 0.9}
  - {label: tray-shelf-shifted, file: ../domains/tray_shelf/tray_shelf_shifted.yaml, require: 0.9}
