#!/bin/bash
# behaviour_check.sh BIN OUT — what a behaviour-neutral change must leave byte-identical: HTAMP's plans,
# statuses and counters on nine reference problems (tray/shelf and its variants, two boxes, the kept
# clutter scenes) and FF's plans and search counts on 19 IPC instances under --search ehc and gbfs (when
# ../shared/benchmarks/ipc is there). Run from the source root with the binary of each revision, then
# `diff -r OUT_BEFORE OUT_AFTER`: empty means the same behaviour. Timings are filtered out.
set -u
if [ $# -ne 2 ]; then echo "usage: tools/behaviour_check.sh BIN OUT" >&2; exit 2; fi
bin=$1; out=$2
mkdir -p "$out/htamp" "$out/ipc"
scenes=results/htamp/clutter/scenes
solve() {  # name problem seed
  "$bin" solve "$2" --seed "$3" --timeout 120 -o "$out/htamp/$1.json" 2>&1 |
    sed '/^time:/d;/^counters:/d;/ s$/d' > "$out/htamp/$1.txt"
  echo "$1: $(grep -m1 '^status' "$out/htamp/$1.txt")"
}
solve tray1 domains/tray_shelf/tray_shelf.yaml 1
solve tray2 domains/tray_shelf/tray_shelf.yaml 2
solve shifted3 domains/tray_shelf/tray_shelf_shifted.yaml 3
solve mirrored3 domains/tray_shelf/tray_shelf_mirrored.yaml 3
solve twoboxes1 domains/stacking/two_boxes.yaml 1
solve c15s1 $scenes/clutter_15_s1.yaml 1
solve c20s2 $scenes/clutter_20_s2.yaml 1
solve c25s3 $scenes/clutter_25_s3.yaml 1
solve c30s1 $scenes/clutter_30_s1.yaml 1
ipc=../shared/benchmarks/ipc
[ -d "$ipc" ] || { echo "no $ipc: IPC part skipped"; exit 0; }
for spec in blocks-strips-typed:10,30,60,90 depots-strips-automatic:1,5,10,15,20 \
            elevator-adl-full-typed:30,60,100,124,140 gripper-round-1-adl:5,15 gripper-round-1-strips:10 \
            logistics-strips-typed:20,50,80 movie-round-1-adl:10; do
  d=${spec%%:*}
  for k in $(echo "${spec#*:}" | tr , ' '); do
    for s in ehc gbfs; do
      "$bin" pddl "$ipc/$d/domain.pddl" "$ipc/$d/instances/instance-$k.pddl" --search $s --timeout 60 2>&1 |
        grep -v -i "time\|seconds\| s$\|ms" > "$out/ipc/$d-$k-$s.txt"
    done
  done
done
echo "IPC: $(ls "$out/ipc" | wc -l) runs"
