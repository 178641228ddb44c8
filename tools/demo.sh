#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine, builds htamp and runs the main demo: HTAMP plans a
# pick-and-place scene (FF search with the geometric heuristic, lazy RRT-Connect motions), the hybrid plan
# is executed in MuJoCo with friction grasps and judged by the physics, frames and a contact sheet are
# rendered offscreen (OSMesa); a clutter-15 scene is planned and run with a video and a contact sheet; and a
# 20-scene sweep prints its report.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)" --target htamp
mkdir -p out/demo
./build/htamp pick-place --seed 1 --problem-out out/demo/problem.yaml > /dev/null
./build/htamp solve out/demo/problem.yaml --seed 1 --out out/demo/plan.json
./build/htamp execute out/demo/problem.yaml out/demo/plan.json --frames out/demo/frames --fps 10 \
  --contact-sheet out/demo/contact-sheet.png --verdict out/demo/verdict.json > /dev/null
echo "physics verdict (out/demo/verdict.json): $(grep -o '"success": [a-z]*' out/demo/verdict.json | tail -1)"
# A cluttered table (paper section 8): the benchmark's clutter-15 scene 2 (with its witness, a plan that
# holds in MuJoCo), planned by HTAMP and run in MuJoCo, with a video and a contact sheet.
./build/htamp generate clutter --objects 15 --seed 2 -o out/demo/clutter-15.yaml
./build/htamp solve out/demo/clutter-15.yaml --seed 1 --out out/demo/clutter-15-plan.json
./build/htamp execute out/demo/clutter-15.yaml out/demo/clutter-15-plan.json --video out/demo/clutter-15.mp4 \
  --contact-sheet out/demo/clutter-15-contact-sheet.png --verdict out/demo/clutter-15-verdict.json > /dev/null
echo "clutter-15 physics verdict: $(grep -o '"success": [a-z]*' out/demo/clutter-15-verdict.json | tail -1)"
./build/htamp sweep experiments/pick_place.yaml --out out/demo/sweep --force
echo "demo: plan out/demo/plan.json, frames out/demo/frames, contact sheet out/demo/contact-sheet.png,"
echo "      clutter-15: out/demo/clutter-15.mp4 and out/demo/clutter-15-contact-sheet.png,"
echo "      sweep of 20 scenes out/demo/sweep/report.md"
