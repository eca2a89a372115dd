#!/usr/bin/env bash
# The main job on the shipped defaults: installs what is needed, builds, and runs `auger demo`
# (predictions from tables/default.augtab for the paper's conveyor, the theoretical methods
# beside them, and the suggested speed), then replays the shipped plant sample if it exists.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
build/apps/auger demo
