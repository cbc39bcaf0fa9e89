#!/usr/bin/env bash
# The main job on a bundled example: installs what is missing, builds, generates the paper's
# cube, extracts its closed feature lines and scores them against the exact ground truth.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh > /dev/null
mkdir -p out
./build/sharplines generate cube -o out/cube.ply --gt out/cube_gt.obj
./build/sharplines detect out/cube.ply -o out/cube_lines.obj --report out/cube_report.json
./build/sharplines eval out/cube_lines.obj out/cube_gt.obj
echo "wrote out/cube.ply (cloud), out/cube_lines.obj (lines), out/cube_report.json (report)"
