#!/usr/bin/env bash
# The README's first command: installs what is missing, builds the `sharplines` tool alone
# (the tests and benchmarks are scripts/test.sh's, in the same ./build), generates the paper's
# cube, extracts its closed feature lines, scores them against the exact ground truth and
# draws them: the pipeline sheet of `detect --render` and a picture of the cloud with its lines.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
start=$SECONDS
echo "== building the sharplines tool in build/ (only it: the tests are scripts/test.sh's)"
bash scripts/build.sh --target sharplines_cli
built=$((SECONDS - start))
tool=./build/sharplines
mkdir -p out
echo "== the paper's cube: generate, detect, score against the exact ground truth"
"$tool" generate cube -o out/cube.ply --gt out/cube_gt.obj
"$tool" detect out/cube.ply -o out/cube_lines.obj --report out/cube_report.json --render out/cube_pipeline.png
"$tool" eval out/cube_lines.obj out/cube_gt.obj | grep -E '^(precision|recall|F1|chamfer) '
"$tool" render out/cube.ply --lines out/cube_lines.obj --view 30,25 --size 800x600 -o out/cube.png
# --- a real part: the hook for the parts corpus (scripts/corpus.sh) and `sharplines sample` ---
# Runs once both are in the tree: netgen's hinge (Debian's netgen-doc, about 5 MB of packages
# for the light subset), sampled as tests/e2e/test_corpus.cpp samples it (50,000 points, seed 1),
# scored on its sharp edges (the mesh's edges of 30 degrees or more).
part=""
if [ -f scripts/corpus.sh ] && "$tool" sample --help > /dev/null 2>&1; then
  part=hinge
  echo "== a real part: netgen's hinge (scripts/corpus.sh --ci), sampled, detected, scored"
  bash scripts/corpus.sh --ci
  "$tool" sample build/corpus/$part.stl -o out/$part.ply --gt out/${part}_gt.obj --seed 1
  "$tool" detect out/$part.ply -o out/${part}_lines.obj --report out/${part}_report.json --render out/${part}_pipeline.png
  "$tool" eval out/${part}_lines.obj out/${part}_gt.obj --which sharp | grep -E '^(precision|recall|F1) '
  "$tool" render out/$part.ply --lines out/${part}_lines.obj --view 30,25 --size 800x600 -o out/$part.png
fi
echo "== files"
echo "out/cube.png           the cloud with its feature lines (look at this one)"
echo "out/cube_pipeline.png  the method's stages: segmentation, then each graph"
echo "out/cube_lines.obj     the lines (OBJ: v, then l per curve), out/cube_report.json the report"
echo "out/cube.ply           the cloud, out/cube_gt.obj its exact ground-truth edges"
[ -z "$part" ] || echo "out/$part.png, out/${part}_pipeline.png  the same for the real part"
echo "== done: $((SECONDS - start)) s after the packages (build $built s)"
