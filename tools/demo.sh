#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine, builds htamp and runs the main demo: HTAMP plans a
# pick-and-place scene (FF search with the geometric heuristic, lazy RRT-Connect motions), the hybrid plan
# is executed in MuJoCo with friction grasps and judged by the physics, frames and a contact sheet are
# rendered offscreen (OSMesa), and a 20-scene sweep prints its report.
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
./build/htamp sweep experiments/pick_place.yaml --out out/demo/sweep
echo "demo: plan out/demo/plan.json, frames out/demo/frames, contact sheet out/demo/contact-sheet.png,"
echo "      sweep of 20 scenes out/demo/sweep/report.md"
