# The sweep of the Slurm integration test (tests/harness/slurm_sweep_test.sh): six fast pick-and-place
# runs, planned and run in MuJoCo, in three array tasks.
name: slurm-sweep
timeout: 30
trials: 5
planner_seeds: [1, 2]
execute: true
memory_limit: 1024
groups:
  - {label: pick-place, pick_place: {seeds: [1, 2, 3]}}
