#!/usr/bin/env bash
# Fingerprints what sharplines makes on every generated shape, sampling and noise level of
# docs/QUALITY.md (scripts/quality.sh's tables): lines, labels, stage graphs and the report's
# figures (timings left out), from `detect` and `segment`. Run it with two builds and diff the
# manifests: a refactoring that claims to change nothing must give identical files.
#   scripts/identity.sh SHARPLINES_BINARY OUT_DIR     (writes OUT_DIR/manifest.txt)
# About 100 runs of 20-50k points: 2-4 minutes on 2 cores.
set -euo pipefail
bin=$(realpath "$1"); out=$2
mkdir -p "$out"; out=$(realpath "$out")
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
py=/usr/bin/python3
# The report without what varies from run to run (timings, seconds) or names the run's files.
strip_report() {
  "$py" -c '
import json, sys
r = json.load(open(sys.argv[1]))
r.pop("timings", None)
r.get("input", {}).pop("file", None)
for s in r.get("stages", []): s.pop("seconds", None)
r.get("localise", {}).pop("seconds", None)
json.dump(r, sys.stdout, sort_keys=True, indent=1)' "$1"
}
# A generated cloud with 1% exact copies and 0.5% far outliers mixed in, as text: the path of
# steps 2-7 on a restriction of step 1 (exact copies, outliers.hpp), which no generated shape takes.
dirty_copy() {  # CLOUD.ply OUT.xyz
  "$py" - "$1" "$2" <<'PY'
import random, struct, sys
data = open(sys.argv[1], "rb").read()
end = data.index(b"end_header\n") + len(b"end_header\n")
header = data[:end].decode().split("\n")
n = int(next(l for l in header if l.startswith("element vertex")).split()[2])
kind = "d" if any(l.startswith("property double x") for l in header) else "f"
pts = list(struct.iter_unpack("<3" + kind, data[end:end + n * 3 * struct.calcsize(kind)]))
rng = random.Random(5)
pts += [pts[rng.randrange(n)] for _ in range(n // 100)]
lo = [min(p[a] for p in pts) for a in range(3)]
hi = [max(p[a] for p in pts) for a in range(3)]
for _ in range(n // 200):
    pts.append(tuple(lo[a] + (hi[a] - lo[a]) * (3 * rng.random() - 1) for a in range(3)))
rng.shuffle(pts)
with open(sys.argv[2], "w") as out:
    for p in pts: out.write("%.9g %.9g %.9g\n" % p)
PY
}
run_case() {  # shape sampling noise smooth [dirty]
  local name="$1_$2_$3_$4${5:+_dirty}" dir="$work/$1_$2_$3_$4${5:+_dirty}" cloud=cloud.ply
  mkdir -p "$dir/stages"
  "$bin" generate "$1" --sampling "$2" --noise "$3" -o "$dir/cloud.ply" --gt "$dir/gt.obj" > /dev/null
  if [ -n "${5:-}" ]; then dirty_copy "$dir/cloud.ply" "$dir/cloud.xyz"; cloud=cloud.xyz; fi
  "$bin" detect "$dir/$cloud" -o "$dir/lines.ply" --labels "$dir/labels.ply" --report "$dir/report.json" \
    --stages "$dir/stages" --smooth "$4" -q
  strip_report "$dir/report.json" > "$out/$name.report.json"
  if [ "$4" = snap ]; then
    "$bin" segment "$dir/$cloud" -o "$dir/segment.ply" --report "$dir/segment.json" -q
    strip_report "$dir/segment.json" > "$out/$name.segment.json"
  fi
  (cd "$dir" && md5sum $cloud lines.ply labels.ply stages/* $( [ -f segment.ply ] && echo segment.ply) |
     sed "s|  |  $name/|")
  md5sum < "$out/$name.report.json" | sed "s|-|$name/report.figures|"
  [ ! -f "$out/$name.segment.json" ] || md5sum < "$out/$name.segment.json" | sed "s|-|$name/segment.figures|"
}
{
  for shape in cube cylinders lblock cone brick opencube plane; do
    for sampling in uniform scanner; do
      for noise in 0 0.1 0.3 0.6 1.0; do run_case $shape $sampling $noise snap; done
    done
  done
  for shape in cube cylinders lblock cone; do
    for sampling in uniform scanner; do
      for noise in 0 0.1; do run_case $shape $sampling $noise taubin; done
    done
    run_case $shape uniform 0 none
  done
  for noise in 0 0.3; do run_case cube uniform $noise snap dirty; run_case opencube scanner $noise snap dirty; done
} > "$out/manifest.txt"
echo "$(wc -l < "$out/manifest.txt") fingerprints in $out/manifest.txt"
