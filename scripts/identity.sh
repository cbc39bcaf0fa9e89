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
json.dump(r, sys.stdout, sort_keys=True, indent=1)' "$1"
}
run_case() {  # shape sampling noise smooth
  local name="$1_$2_$3_$4" dir="$work/$1_$2_$3_$4"
  mkdir -p "$dir/stages"
  "$bin" generate "$1" --sampling "$2" --noise "$3" -o "$dir/cloud.ply" --gt "$dir/gt.obj" -q
  "$bin" detect "$dir/cloud.ply" -o "$dir/lines.ply" --labels "$dir/labels.ply" --report "$dir/report.json" \
    --stages "$dir/stages" --smooth "$4" -q
  strip_report "$dir/report.json" > "$out/$name.report.json"
  if [ "$4" = snap ]; then
    "$bin" segment "$dir/cloud.ply" -o "$dir/segment.ply" --report "$dir/segment.json" -q
    strip_report "$dir/segment.json" > "$out/$name.segment.json"
  fi
  (cd "$dir" && md5sum cloud.ply lines.ply labels.ply stages/* $( [ -f segment.ply ] && echo segment.ply) |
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
} > "$out/manifest.txt"
echo "$(wc -l < "$out/manifest.txt") fingerprints in $out/manifest.txt"
