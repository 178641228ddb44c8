#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine and runs the fast test suite.
# Heavy sweeps carry the CTest label "heavy" and are excluded here: ctest --test-dir build -L heavy
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHTAMP_WERROR=ON
cmake --build build -j"$(nproc)"
ctest --test-dir build -LE heavy --output-on-failure -j"$(nproc)"
