#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine, builds htamp and runs the main demo.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)" --target htamp
./build/htamp motion-demo --seed 1
