#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine, builds htamp and runs the main demo:
# a scripted pick-and-place (IK, RRT-Connect, time-parameterized trajectories) executed in MuJoCo with
# friction grasps, judged by the physics, with PNG frames and a contact sheet rendered offscreen (OSMesa).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)" --target htamp
mkdir -p out/demo
./build/htamp pick-place --seed 1 --frames out/demo/frames --fps 10 \
  --contact-sheet out/demo/contact-sheet.png --plan-out out/demo/plan.json \
  --problem-out out/demo/problem.yaml --verdict out/demo/verdict.json
echo "demo: frames in out/demo/frames, contact sheet out/demo/contact-sheet.png, plan out/demo/plan.json, verdict out/demo/verdict.json"
