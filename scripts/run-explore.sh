#!/usr/bin/env bash
# The main job: builds HeRO and flies the default exploration mission — the mission tree on the
# real maps, planners and mobility services in the simulated mine, HeRO and the flight controller
# in the loop — then says where the run folder and its report are. Ctrl-C ends the run cleanly with
# a complete run folder.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${HERO_BUILD_DIR:-build}"
mission="${1:-missions/explore/mine_entrance_calm.yaml}"
out="runs/$(basename "$mission" .yaml)"
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j2 --target hero
status=0
"$build_dir/bin/hero" explore "$mission" --out "$out" || status=$?
echo "run folder: $out (report: $out/report.svg, summary: $out/summary.json, Groot2 log: $out/tree.btlog)"
exit "$status"
