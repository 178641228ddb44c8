#!/usr/bin/env bash
# A sweep as a Slurm array job on a real one-node cluster (tools/slurm-local.sh): `htamp sweep --slurm`
# writes the job, submit.sh submits the array (one shard per task) and the merge; the merged report must
# equal the report of the same sweep run serially (wall-clock figures left out: they differ run to run),
# and the merged runs must be the serial runs, same plans.
# usage: slurm_sweep_test.sh HTAMP_BINARY WORK_DIR
set -euo pipefail
htamp=$(realpath "$1")
work=$(realpath -m "$2")
src=$(cd "$(dirname "$0")/../.." && pwd)
config="$src/tests/harness/data/slurm_sweep.yaml"
rm -rf "$work"
mkdir -p "$work"
cluster="$work/cluster"
trap 'bash "$src/tools/slurm-local.sh" stop "$cluster" >/dev/null 2>&1 || true' EXIT
bash "$src/tools/slurm-local.sh" start "$cluster"
export SLURM_CONF="$cluster/slurm.conf"

"$htamp" sweep "$config" --slurm "$work/job" --shards 3
grep -q -- '--array=1-3' "$work/job/sweep.sbatch"
bash "$work/job/submit.sh"

# Wait for the array and the merge (at most three minutes).
for _ in $(seq 360); do
  [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
  sleep 0.5
done
if [ -n "$(squeue -h -o %i)" ]; then
  echo "slurm test: jobs still queued after 180 s:" >&2
  squeue >&2
  exit 1
fi
[ -f "$work/job/report/report.md" ] || { echo "slurm test: no merged report" >&2; cat "$work/job/logs/"*.log >&2 || true; exit 1; }
for k in 1 2 3; do [ -s "$work/job/shard-$k/runs.csv" ] || { echo "slurm test: shard $k wrote no runs" >&2; exit 1; }; done

"$htamp" sweep "$config" --out "$work/serial" >/dev/null
"$htamp" report "$work/job/report" --no-times --title t > "$work/merged.md"
"$htamp" report "$work/serial" --no-times --title t > "$work/serial.md"
diff "$work/serial.md" "$work/merged.md"
# Same runs, same outcomes, same plans (the columns that do not hold wall-clock times).
outcomes() { /usr/bin/python3 -c "import csv,sys
for r in csv.DictReader(open(sys.argv[1], newline='')):
    print(r['run_index'], r['run_id'], r['planner'], r['physics'], r['success'], r['plan_length'], r['plan_hash'], r['config_hash'])" "$1"; }
outcomes "$work/serial/runs.csv" > "$work/serial.txt"
outcomes "$work/job/report/runs.csv" > "$work/merged.txt"
diff "$work/serial.txt" "$work/merged.txt"
[ "$(wc -l < "$work/serial.txt")" -eq 6 ] || { echo "slurm test: expected 6 runs" >&2; exit 1; }
echo "slurm test: merged report of 3 array tasks equals the serial report (6 runs)"
