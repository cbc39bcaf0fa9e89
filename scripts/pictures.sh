#!/usr/bin/env bash
# Regenerates the README's pictures (docs/images/*.png) from the generated shapes: the
# pipeline sheet of `detect --render` for cube, cylinders, brick and lblock, and one
# `render` of the cube's final lines over its segmentation.
# Usage: scripts/pictures.sh [BUILD_DIR]   (default: build; the tool must be built)
set -euo pipefail
cd "$(dirname "$0")/.."
tool="${1:-build}/sharplines"
[[ -x "$tool" ]] || { echo "pictures.sh: $tool not built (run scripts/build.sh)" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p docs/images
for shape in cube cylinders brick lblock; do
  "$tool" generate "$shape" -o "$work/$shape.ply" > /dev/null
  "$tool" detect "$work/$shape.ply" -o "$work/${shape}_lines.obj" --labels "$work/${shape}_labels.ply" \
    --render "docs/images/${shape}_pipeline.png" -q
done
"$tool" render "$work/cube.ply" --lines "$work/cube_lines.obj" --labels "$work/cube_labels.ply" \
  --view 30,25 --size 640x480 -o docs/images/cube_render.png
ls -l docs/images/*.png
