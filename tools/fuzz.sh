#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ (clang, ASan + UBSan, in build-fuzz/) and runs each for SECONDS.
#   tools/fuzz.sh SECONDS [TARGET...]     TARGET: pddl problem_yaml plan_json experiment (default: all)
#   HTAMP_FUZZ_PARALLEL=N: N targets at a time; HTAMP_FUZZ_JOBS=N: build jobs (default 2)
# Each run starts from the seed corpus in fuzz/corpus/TARGET and keeps what it finds in
# build-fuzz/corpus/TARGET (the repository's seeds stay as they are); a crashing input is written to
# build-fuzz/artifacts/ and the script exits 1. The last line per target: runs, coverage, corpus size.
set -euo pipefail
cd "$(dirname "$0")/.."
SECS=${1:?usage: tools/fuzz.sh SECONDS [pddl|problem_yaml|plan_json|experiment]...}
shift
TARGETS=("$@")
[ ${#TARGETS[@]} -gt 0 ] || TARGETS=(pddl problem_yaml plan_json experiment)
BUILD=${HTAMP_FUZZ_BUILD:-build-fuzz}

command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found (tools/install-deps.sh installs clang)"; exit 2; }
LAUNCHER=()
command -v ccache >/dev/null && LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
# HTAMP_FUZZ_NO_BUILD=1: run the targets as built (e.g. while another build runs in the same folder).
if [ -z "${HTAMP_FUZZ_NO_BUILD:-}" ]; then
cmake -S . -B "$BUILD" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DHTAMP_SANITIZE=ON -DHTAMP_FUZZ=ON "${LAUNCHER[@]}" >/dev/null
cmake --build "$BUILD" -j"${HTAMP_FUZZ_JOBS:-2}" --target "${TARGETS[@]/#/fuzz_}"
fi

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
mkdir -p "$BUILD/artifacts" "$BUILD/logs"
# One target: its run, then its summary line in $BUILD/logs/TARGET.summary; returns 1 on a finding.
run_one() {
  local t=$1 log="$BUILD/logs/$1.log" verdict=clean rc=0
  mkdir -p "$BUILD/corpus/$t"
  "$BUILD/fuzz_$t" -max_total_time="$SECS" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$BUILD/artifacts/$t-" "$BUILD/corpus/$t" "fuzz/corpus/$t" >"$log" 2>&1 || rc=1
  [ $rc -eq 0 ] || verdict="FINDING (see $log and $BUILD/artifacts/)"
  local runs last
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 | grep -oE 'cov: [0-9]+ ft: [0-9]+ corp: [0-9]+/[0-9]+[a-zA-Z]*' || true)
  echo "fuzz $t: ${SECS} s, ${runs:-?} runs, ${last:-no stats}, $(ls "$BUILD/corpus/$t" | wc -l) inputs kept: $verdict" \
    | tee "$BUILD/logs/$t.summary"
  return $rc
}
# HTAMP_FUZZ_PARALLEL targets at a time (default 1: the machine is shared).
status=0
pids=()
for t in "${TARGETS[@]}"; do
  run_one "$t" &
  pids+=($!)
  if [ ${#pids[@]} -ge "${HTAMP_FUZZ_PARALLEL:-1}" ]; then
    wait "${pids[0]}" || status=1
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || status=1; done
exit $status
