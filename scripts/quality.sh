#!/usr/bin/env bash
# Regenerates docs/QUALITY.md: the method on the generated parts, scored against their exact
# ground truth, for both smoothing methods. Takes about a minute on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh > /dev/null
table=./build/bench/quality_table
{
  echo "# Quality on the generated parts"
  echo
  echo "Regenerate with \`bash scripts/quality.sh\` (machine: $(nproc) cores, $(uname -m), $(date -u +%Y-%m-%d))."
  echo "Default parameters, no per-shape tuning. P, R, F1: curve precision, recall and F1 of the"
  echo "sharp lines at the evaluator's default tolerance (2 x spacing); chamfer: mean symmetric"
  echo "distance to the true edges, in units of the point spacing; noise: Gaussian sigma along the"
  echo "normal in spacings; scanner: density varying 3x in stripes. Sharp and border lines are"
  echo "scored apart (the prediction's sharp curves against the sharp GT; border F1 likewise)."
  echo "est. noise: the noise sharplines measured (report \`measure.noise\`), in true spacings;"
  echo "alpha: the growth threshold it used (8 on clean clouds; derived from the normal noise on"
  echo "noisy ones, where normals are refitted and filtered: noise.hpp)."
  echo
  echo "## Default smoothing (snap onto the intersection of the fitted faces)"
  echo
  $table --smooth snap --shapes cube,cylinders,lblock,cone,brick,opencube,plane --noise 0,0.1,0.3,0.6,1.0 --sampling uniform,scanner --stages
  echo
  echo "## Taubin smoothing (lambda 0.5, mu -0.53, 20 iterations), for comparison"
  echo
  $table --smooth taubin --shapes cube,cylinders,lblock,cone --noise 0,0.1 --sampling uniform,scanner
  echo
  echo "## No smoothing (the lines through the cluster centres)"
  echo
  $table --smooth none --shapes cube,cylinders,lblock,cone --noise 0 --sampling uniform
} > docs/QUALITY.md.tmp
mv docs/QUALITY.md.tmp docs/QUALITY.md
echo "wrote docs/QUALITY.md"
