#!/usr/bin/env bash
# Builds HeRO and replays the bundled EuRoC V1_01 configuration with its fault
# schedule through the resiliency logic; results land in runs/v1_01_easy_faults/.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${HERO_BUILD_DIR:-build}"
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j2 --target hero
"$build_dir/bin/hero" replay missions/replay/v1_01_easy_faults.yaml --out runs/v1_01_easy_faults
