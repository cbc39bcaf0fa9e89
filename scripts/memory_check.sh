#!/usr/bin/env bash
# Prints the memory check's estimate (resources.hpp) beside the measured peak resident size
# (/usr/bin/time -v, "Maximum resident set size") of the same command, as the rows of the
# table in docs/MEMORY.md.
#   scripts/memory_check.sh [--sizes "1000000 10000000"] [--shapes "cube cylinders"]
#                           [--noise "0 0.3"] [--ks "10 20 40"] [--runs "plain labels"]
# runs: plain (detect), labels (detect --labels), render (detect --render), stages
# (detect --stages), segment. Each row runs k = 20 except plain, which runs every --ks.
# Clouds (binary PLY) are generated into $MEMORY_DIR (default: a temporary folder, removed at
# exit; when given, kept and reused). Uses $BUILD_DIR/sharplines (default build), built first.
# Estimates come from the tool itself: run with SHARPLINES_MEM_AVAILABLE=1 it refuses and
# names its estimate. "path" is the noise path the run took (report: measure.filtered);
# "estimate" is the one of that path (for a clean path, the estimate with
# --noise-threshold -1), "check" the one the check uses before the path is known (the
# larger of the two).
set -euo pipefail
cd "$(dirname "$0")/.."

sizes="1000000 10000000"; shapes="cube cylinders"; noises="0 0.3"; ks="10 20 40"; runs="plain labels"
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || { echo "memory_check.sh: $1 needs a value" >&2; exit 2; }
  case "$1" in
    --sizes) sizes="$2" ;;
    --shapes) shapes="$2" ;;
    --noise) noises="$2" ;;
    --ks) ks="$2" ;;
    --runs) runs="$2" ;;
    *) echo "memory_check.sh: unknown argument $1 (see the head of this script)" >&2; exit 2 ;;
  esac
  shift 2
done
[ -x /usr/bin/time ] || { echo "memory_check.sh: needs GNU time (Debian package time)" >&2; exit 1; }
dir=${BUILD_DIR:-build}
if [ ! -f "$dir/CMakeCache.txt" ]; then cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release > /dev/null; fi
cmake --build "$dir" -j2 --target sharplines_cli > /dev/null
tool="$(cd "$dir" && pwd)/sharplines"
if [ -n "${MEMORY_DIR:-}" ]; then
  work="$MEMORY_DIR"; mkdir -p "$work"
else
  work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
fi

# The estimate, in MB (10^6 bytes), and the stage, from the refusal of a 1-byte machine.
estimate() {
  local err
  err="$(SHARPLINES_MEM_AVAILABLE=1 "$tool" "$@" 2>&1 >/dev/null || true)"
  sed -nE 's/.* need about ([0-9.]+) (MiB|GiB) of memory at the peak \(([^)]*)\).*/\1 \2 \3/p' <<< "$err" |
    awk '{ f = ($2 == "GiB") ? 1073741824 : 1048576; s = $3; for (i = 4; i <= NF; i++) s = s " " $i;
           printf "%.0f\t%s\n", $1 * f / 1e6, s }'
}

printf '| shape | points | noise | k | run | path | check MB | estimate MB (stage) | peak MB | estimate / peak | seconds |\n'
printf '|---|---:|---:|---:|---|---|---:|---|---:|---:|---:|\n'
for n in $sizes; do
  for shape in $shapes; do
    for noise in $noises; do
      cloud="$work/${shape}_${n}_${noise}.ply"
      [ -s "$cloud" ] || "$tool" generate "$shape" --points "$n" --noise "$noise" -o "$cloud" > /dev/null
      for run in $runs; do
        kk=20; [ "$run" = plain ] && kk="$ks"
        for k in $kk; do
          case "$run" in
            plain) args=(detect "$cloud" -o "$work/l.obj") ;;
            labels) args=(detect "$cloud" -o "$work/l.obj" --labels "$work/labels.ply") ;;
            render) args=(detect "$cloud" -o "$work/l.obj" --render "$work/sheet.png") ;;
            stages) mkdir -p "$work/stages"; args=(detect "$cloud" -o "$work/l.obj" --stages "$work/stages") ;;
            segment) args=(segment "$cloud" -o "$work/labels.ply") ;;
            *) echo "memory_check.sh: unknown run $run" >&2; exit 2 ;;
          esac
          args+=(--k "$k" --report "$work/r.json" -q)
          /usr/bin/time -v -o "$work/time.txt" "$tool" "${args[@]}" > /dev/null 2> "$work/err.txt" ||
            { echo "memory_check.sh: ${args[*]} failed:" >&2; cat "$work/err.txt" >&2; exit 1; }
          peak=$(awk -F: '/Maximum resident set size/ { gsub(/ /, "", $2); printf "%.0f", $2 * 1024 / 1e6 }' "$work/time.txt")
          secs=$(awk -F': ' '/Elapsed \(wall clock\)/ { n = split($2, t, ":"); s = 0; for (i = 1; i <= n; i++) s = s * 60 + t[i]; printf "%.0f", s }' "$work/time.txt")
          if grep -q '"filtered": *true' "$work/r.json"; then path=noisy; else path=clean; fi
          IFS=$'\t' read -r check _ <<< "$(estimate "${args[@]}")"
          if [ $path = clean ]; then
            IFS=$'\t' read -r est stage <<< "$(estimate "${args[@]}" --noise-threshold -1)"
          else
            IFS=$'\t' read -r est stage <<< "$(estimate "${args[@]}")"
          fi
          ratio=$(awk -v e="$est" -v p="$peak" 'BEGIN { printf "%.2f", e / p }')
          printf '| %s | %s | %s | %s | %s | %s | %s | %s (%s) | %s | %s | %s |\n' \
            "$shape" "$n" "$noise" "$k" "$run" "$path" "$check" "$est" "$stage" "$peak" "$ratio" "$secs"
        done
      done
    done
  done
done
