#!/usr/bin/env bash
# Regenerates docs/QUALITY.md: the method on the generated parts, scored against their exact
# ground truth, for both smoothing methods; then the real parts of the corpus (scripts/corpus.sh,
# scripts/corpus_quality.py), with one picture per part in docs/images/corpus_*.png.
# Takes about a minute on 2 cores for the generated parts; the corpus, 120 runs of sample,
# detect and eval at 50k points, and its scans: the whole script took 3 min on 2 idle cores
# (2026-12-24; 21 min in 2026-12 on cores shared with other jobs).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh > /dev/null
bash scripts/corpus.sh > /dev/null
/usr/bin/python3 -c 'import numpy' 2> /dev/null || apt-get install -y -q python3-numpy > /dev/null
table=./build/bench/quality_table
{
  echo "# Quality on the generated parts and on real ones"
  echo
  echo "Regenerate with \`bash scripts/quality.sh\` (machine: $(nproc) cores, $(uname -m), $(date -u +%Y-%m-%d))."
  echo "Default parameters, no per-shape tuning. One unit for every length: s, the mean distance"
  echo "from a point to its nearest neighbour in the clean cloud (the generator measures it before"
  echo "adding noise; about 0.5 sqrt(area / points)). noise: Gaussian sigma along the exact normal,"
  echo "in s. P, R, F1: curve precision, recall and F1 of the sharp lines at the evaluator's default"
  echo "tolerance T = 2 s; F1 at 1 s: the same at T = 1 s; chamfer: mean symmetric distance to the"
  echo "true edges, in s. scanner: density varying 3x in stripes. Sharp and border lines are scored"
  echo "apart (the prediction's sharp curves against the sharp GT; border F1 likewise)."
  echo "est. noise: the noise sharplines measured (report \`measure.noise\`), in the true s;"
  echo "alpha: the growth threshold it used (8 on clean clouds; derived from the normal noise on"
  echo "noisy ones, where normals are refitted and filtered: noise.hpp). The pipeline switches to"
  echo "its noise path above a measured noise of 0.065 x its own length unit, the median Delaunay"
  echo "edge less noise (report \`measure.edge_spacing\`, about 2.2 s): about 0.14 s (0.05, 0.11 s,"
  echo "before 2026-12-24)."
  echo "Tables before 2026-12-17 gave noise and chamfer in sqrt(area / points), about 2 s, and"
  echo "scored at T = 2 sqrt(area / points), about 4 s: their 0.3 is about 0.6 s here."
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
  echo
  echo "## Real parts (the corpus)"
  echo
  echo "Meshes of real mechanical parts made by other people, shipped in Debian packages"
  echo "([data/corpus/parts.tsv](../data/corpus/parts.tsv): package, version, path, licence and sha256"
  echo "of each file; \`bash scripts/corpus.sh\` extracts and converts them). Each is sampled as it is"
  echo "(\`sharplines sample\`, its own size and units: the method has no absolute length), then"
  echo "\`detect\` with default parameters, then \`eval --which sharp\`. Ground truth: mesh edges of"
  echo "dihedral angle >= 30 deg are sharp; 10-30 deg (facetted fillets and cylinders) ambiguous:"
  echo "predicted length there counts neither way. Every distance is in s, the mean nearest-neighbour"
  echo "distance of the clean cloud; tolerance T = 2 s; noise: Gaussian sigma in s. est. noise: the"
  echo "noise sharplines measured (report \`measure.noise\`, in s). median: the median distance from"
  echo "the predicted sharp lines to the nearest true crease (sharp or ambiguous). ambiguous: the"
  echo "share of the predicted length that lies on ambiguous creases. seconds: \`detect\`, wall clock."
  echo "Pictures (clean, uniform): the lines found (left), the ground truth (right: sharp red, border"
  echo "blue, ambiguous orange)."
  echo
  /usr/bin/python3 scripts/corpus_quality.py ./build/sharplines build/corpus docs/images
  echo
  echo "## Scans of the corpus (the scanner simulator)"
  echo
  echo "Each part of the corpus as a scanner sees it: \`sharplines sample --scan\` (README, \"Parts"
  echo "corpus\"; scan.hpp), 3 to 6 views by part from seeded positions, about 65,000 points, then"
  echo "\`detect\` with default parameters and \`eval\` against the ground truth restricted to what"
  echo "the views saw (a crease seen on one side only is border there; unseen creases are not"
  echo "scored; the seen surface's own end inside a face, at an occlusion shadow or a grazing"
  echo "silhouette, is border too). Regenerate alone with \`/usr/bin/python3 scripts/scan_quality.py"
  echo "build/sharplines build/corpus\` (about 10 s a part)."
  echo
  /usr/bin/python3 scripts/scan_quality.py ./build/sharplines build/corpus
  # Sections kept as they are: regenerated by their own scripts, named in their text.
  [ -f docs/QUALITY.md ] && /usr/bin/python3 - docs/QUALITY.md <<'PY'
import re, sys
text = open(sys.argv[1], encoding="utf-8").read()
for title in ("## CAD fit",):
    m = re.search("^" + re.escape(title) + ".*?(?=^## |\\Z)", text, re.S | re.M)
    if m:
        print()
        print(m.group(0).rstrip())
PY
} > docs/QUALITY.md.tmp
mv docs/QUALITY.md.tmp docs/QUALITY.md
echo "wrote docs/QUALITY.md"
