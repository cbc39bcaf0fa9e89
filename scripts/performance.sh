#!/usr/bin/env bash
# Regenerates docs/PERFORMANCE.md: `sharplines detect` on generated clouds (cube and cylinders,
# binary PLY, random point order) of 100k, 1M, 4M and 10M points: per-stage seconds (from
# --report), wall time of the whole command, points per second, peak resident memory
# (/usr/bin/time -v) per point, alone and on top of the input file; and, alternately on the
# same file, the normal estimation (k = 20) of PCL, Open3D and a plain nanoflann + PCA floor
# (bench/peers/), each skipped as "not installed" when missing. Median of 3 runs each up to
# 1M points, 1 run above.
#   scripts/performance.sh [--quick] [--out FILE]
# --quick: 100k points, cube only, sharplines only (no peers), written to FILE (default: a
# temporary file); well under 2 minutes. Fails (non-zero) when detect fails.
# Builds in $BUILD_DIR (default: build). Clouds are generated in a scratch folder removed at exit.
set -euo pipefail
cd "$(dirname "$0")/.."

quick=0
out=""
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --out) [ $# -ge 2 ] || { echo "performance.sh: --out needs a file" >&2; exit 2; }; out="$2"; shift ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) echo "performance.sh: unknown argument $1 (usage: scripts/performance.sh [--quick] [--out FILE])" >&2; exit 2 ;;
  esac
  shift
done
dir=${BUILD_DIR:-build}
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
if [ -z "$out" ]; then
  if [ $quick -eq 1 ]; then out="$(mktemp --suffix=.md)"; else out=docs/PERFORMANCE.md; fi
fi

if [ $quick -eq 1 ]; then
  sizes=(100000); shapes=(cube)
else
  sizes=(100000 1000000 4000000 10000000); shapes=(cube cylinders)
fi
runs_for() { if [ "$1" -le 1000000 ]; then echo 3; else echo 1; fi; }

# --- build what is needed -------------------------------------------------------------------
if [ $quick -eq 0 ] || [ ! -f "$dir/CMakeCache.txt" ]; then
  peers_flag=()
  [ $quick -eq 1 ] || peers_flag=(-DSHARPLINES_BENCH_PEERS=ON)
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release "${peers_flag[@]}" > "$work/configure.log" 2>&1 ||
    { cat "$work/configure.log"; exit 1; }
fi
targets=(sharplines_cli)
if [ $quick -eq 0 ]; then
  known="$(cmake --build "$dir" --target help 2>/dev/null || true)"
  for t in floor_normals pcl_normals; do
    grep -qw "$t" <<< "$known" && targets+=("$t")
  done
fi
cmake --build "$dir" -j"$(nproc)" --target "${targets[@]}" > "$work/build.log" 2>&1 ||
  { tail -50 "$work/build.log"; exit 1; }
tool="$dir/sharplines"

# Peers: a peer is a command that prints "seconds S ..." for a cloud, or absent.
declare -A peer_cmd=()
peers=(pcl open3d floor)
# The peers run with the huge-page malloc sharplines gives itself (app/huge_pages.hpp), so
# that both sides have the same memory (peer_env empty otherwise: `env CMD` runs CMD as it is).
peer_env=""
huge_pages="no (the kernel's transparent huge pages are not in madvise mode, or GLIBC_TUNABLES is set)"
if grep -q '\[madvise\]' /sys/kernel/mm/transparent_hugepage/enabled 2> /dev/null && [ -z "${GLIBC_TUNABLES:-}" ]; then
  peer_env="GLIBC_TUNABLES=glibc.malloc.hugetlb=1"
  huge_pages="yes: sharplines restarts itself with GLIBC_TUNABLES=glibc.malloc.hugetlb=1, and the peers run with it too"
fi
if [ $quick -eq 0 ]; then
  [ -x "$dir/bench/pcl_normals" ] && peer_cmd[pcl]="$dir/bench/pcl_normals"
  /usr/bin/python3 -c "import open3d" > /dev/null 2>&1 && peer_cmd[open3d]="/usr/bin/python3 bench/peers/open3d_normals.py"
  [ -x "$dir/bench/floor_normals" ] && peer_cmd[floor]="$dir/bench/floor_normals"
fi

# Peak memory needs GNU time (Debian package `time`); installed when missing and possible.
if [ ! -x /usr/bin/time ] && [ "$(id -u)" -eq 0 ] && command -v apt-get > /dev/null; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q time > /dev/null 2>&1 || true
fi
have_time=0
[ -x /usr/bin/time ] && have_time=1

# --- measuring --------------------------------------------------------------------------------
now() { date +%s.%N; }
load1() { cut -d' ' -f1 /proc/loadavg; }
# The report's timings (read .. total) and the six graph stages' seconds, space separated.
report_fields() {
  awk '
    /"timings": *\{/ { t = 1; next }
    t && /\}/ { t = 0 }
    t { line = $0; gsub(/[",]/, "", line); split(line, kv, ":"); gsub(/ /, "", kv[1]); v[kv[1]] = kv[2] + 0 }
    /"localise": *\{/ { l = 1; next }
    l && /\}/ { l = 0 }
    l { line = $0; gsub(/[",]/, "", line); split(line, kv, ":"); gsub(/ /, "", kv[1]); lo[kv[1]] = kv[2] + 0 }
    /"name":/ { name = $0; sub(/.*"name": *"/, "", name); sub(/".*/, "", name) }
    /"seconds":/ && name != "" { s = $0; sub(/.*"seconds": */, "", s); sub(/,.*/, "", s); st[name] = s + 0; name = "" }
    END {
      n = split("read neighbours rings normals region_growing outliers graph write total", keys, " ")
      for (i = 1; i <= n; i++) printf "%s ", (keys[i] in v) ? v[keys[i]] : "nan"
      n = split("G_all G_extended G_pruned_mst G_pruned_branches G_closed G_smooth", keys, " ")
      for (i = 1; i <= n; i++) printf "%s ", (keys[i] in st) ? st[keys[i]] : "nan"
      printf "%s ", ("noise" in v) ? v["noise"] : "nan"  # last: added after the columns above
      printf "%s ", ("order" in v) ? v["order"] : "nan"
      printf "%s ", ("border" in v) ? v["border"] : "nan"
      n = split("fit_seconds on_data_seconds geometry_seconds seconds", keys, " ")
      for (i = 1; i <= n; i++) printf "%s ", (keys[i] in lo) ? lo[keys[i]] : "nan"
      printf "\n"
    }' "$1"
}
rss_kb() { awk -F: '/Maximum resident set size/ { gsub(/ /, "", $2); print $2 }' "$1"; }

ours_tsv="$work/ours.tsv"    # shape n rep wall rss_kb file_bytes load read .. total G_all .. G_smooth
peers_tsv="$work/peers.tsv"  # shape n rep peer seconds
: > "$ours_tsv"; : > "$peers_tsv"
load_start="$(uptime)"
t_start=$(now)
for shape in "${shapes[@]}"; do
  for n in "${sizes[@]}"; do
    cloud="$work/${shape}_$n.ply"
    "$tool" generate "$shape" --points "$n" -o "$cloud" > /dev/null
    bytes=$(stat -c %s "$cloud")
    runs=$(runs_for "$n")
    for rep in $(seq 1 "$runs"); do
      echo "== $shape $n points, run $rep/$runs (load $(load1))" >&2
      ld=$(load1)
      t0=$(now)
      status=0
      if [ $have_time -eq 1 ]; then
        /usr/bin/time -v -o "$work/time.txt" "$tool" detect "$cloud" -o "$work/lines.obj" --report "$work/report.json" -q \
          2> "$work/detect.err" || status=$?
      else
        "$tool" detect "$cloud" -o "$work/lines.obj" --report "$work/report.json" -q 2> "$work/detect.err" || status=$?
      fi
      t1=$(now)
      if [ $status -ne 0 ]; then
        echo "performance.sh: sharplines detect failed (exit $status) on $shape, $n points:" >&2
        cat "$work/detect.err" >&2
        exit 1
      fi
      rss=nan
      [ $have_time -eq 1 ] && rss=$(rss_kb "$work/time.txt")
      echo "$shape $n $rep $(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.4f", b - a }') ${rss:-nan} $bytes $ld $(report_fields "$work/report.json")" >> "$ours_tsv"
      for p in "${peers[@]}"; do
        [ -n "${peer_cmd[$p]:-}" ] || continue
        s=failed
        # shellcheck disable=SC2086  # the command is a program and its fixed arguments
        # The peers get the huge-page malloc sharplines gives itself (app/huge_pages.hpp).
        if line=$(env ${peer_env} ${peer_cmd[$p]} "$cloud" 2> "$work/peer.err"); then
          s=$(awk '$1 == "seconds" { print $2 }' <<< "$line")
          [ -n "$s" ] || s=failed
        else
          echo "performance.sh: peer $p failed on $shape $n: $(tail -1 "$work/peer.err")" >&2
        fi
        echo "$shape $n $rep $p $s" >> "$peers_tsv"
      done
    done
    rm -f "$cloud"
  done
done
t_end=$(now)
load_end="$(uptime)"

# --- the document -----------------------------------------------------------------------------
fmt() { awk -v x="$1" 'BEGIN { if (x == "nan" || x == "") print "n/a"; else if (x < 10) printf "%.3f", x; else if (x < 100) printf "%.2f", x; else printf "%.1f", x }'; }
# The run of median wall time of (shape, n): its whole line of ours.tsv.
median_ours() { awk -v s="$1" -v n="$2" '$1 == s && $2 == n' "$ours_tsv" | sort -g -k4,4 | awk '{ l[NR] = $0 } END { print l[int((NR + 1) / 2)] }'; }
median_peer() {
  awk -v s="$1" -v n="$2" -v p="$3" '$1 == s && $2 == n && $4 == p { print $5 }' "$peers_tsv" |
    { grep -v failed || true; } | sort -g | awk '{ l[NR] = $0 } END { if (NR) print l[int((NR + 1) / 2)] }'
}
pretty_n() { awk -v n="$1" 'BEGIN { if (n >= 1e6) printf "%gM", n / 1e6; else printf "%gk", n / 1e3 }'; }
commit="$(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
dirty="$(git status --porcelain --untracked-files=no 2>/dev/null | awk '{ print $2 }' | paste -sd, - || true)"
[ -z "$dirty" ] || commit="$commit (with uncommitted changes to: $dirty)"
compiler="$(awk -F= '/^CMAKE_CXX_COMPILER:/ { print $2 }' "$dir/CMakeCache.txt")"
compiler="$("$compiler" --version 2>/dev/null | head -1) ($(awk -F= '/^CMAKE_BUILD_TYPE:/ { print $2 }' "$dir/CMakeCache.txt"))"
cpu="$(awk -F': ' '/^model name/ { print $2; exit }' /proc/cpuinfo)"
ram="$(awk '/^MemTotal/ { printf "%.1f GiB", $2 / 1048576 }' /proc/meminfo)"
cmdline="bash scripts/performance.sh"
[ $quick -eq 0 ] || cmdline="bash scripts/performance.sh --quick"

{
  echo "# Performance"
  echo
  if [ $quick -eq 1 ]; then
    echo "Made by \`$cmdline\`: 100k cube only, no peers. The full table: \`bash scripts/performance.sh\`."
  else
    echo "Regenerate with \`$cmdline\` (builds in \$BUILD_DIR, default \`build\`; took the duration below on 2 shared cores, most of it 4M and 10M; \`--quick\`: 100k cube only, no peers)."
  fi
  echo
  echo "Peak memory against the memory check's estimate, and the 100M-point cube: [MEMORY.md](MEMORY.md)"
  echo "(\`scripts/memory_check.sh\`; kept apart because its runs take far longer than these)."
  # Its 100M run, measured once there (a figure of its own, not of this script's runs).
  grep -m1 '^\*\*100M cube\*\*' docs/MEMORY.md | sed 's/^/\n/' || true
  echo
  echo "**How to read this.** Each row is one generated cloud (binary PLY, x y z as double, points in"
  echo "random order) run through the whole \`sharplines detect IN -o OUT.obj --report R.json\`, on all"
  echo "cores. Stage columns are the report's \`timings\` in seconds (graph = steps 2-7: the six graph"
  echo "stages, and the chaining and joining of border lines between them; border = the per-point"
  echo "border test of open scans, run on every cloud between steps 5 and 6 (until 2026-12-16 it was"
  echo "counted in graph); order = sorting the points along a Morton"
  echo "curve before step 1 and carrying the per-point results back to file order after step 7);"
  echo "*wall* is the whole command, from starting"
  echo "the process to the lines file written;"
  echo "points/s = points / wall. Peak memory is the process's maximum resident set size"
  echo "(\`/usr/bin/time -v\`) in bytes per input point, alone and minus the input file's size. Rows up"
  echo "to 1M points are the run of median wall time out of 3, larger ones a single run. The peers"
  echo "time only their normal estimation (k-d tree build + k = 20 normals, all cores), run"
  echo "alternately with sharplines on the same file; *ratio* = our whole-pipeline wall time / the"
  echo "peer's normal-estimation time (below 1: the whole of sharplines is faster than their normals"
  echo "alone). The machine is shared: the load column is the 1-minute load average when the run"
  echo "started (2 cores: a load above 2 means something else was running and the times are noisy)."
  echo
  echo "## Machine"
  echo
  echo "| | |"
  echo "|---|---|"
  echo "| CPU | $cpu |"
  echo "| cores | $(nproc) |"
  echo "| RAM | $ram |"
  echo "| date | $(date -u '+%Y-%m-%d %H:%M UTC') |"
  echo "| compiler | $compiler |"
  echo "| huge pages | $huge_pages |"
  echo "| commit | $commit |"
  echo "| load at start | \`$load_start\` |"
  echo "| load at end | \`$load_end\` |"
  echo "| duration | $(awk -v a="$t_start" -v b="$t_end" 'BEGIN { printf "%.0f s", b - a }') |"
  [ $have_time -eq 1 ] || echo "| peak memory | not measured: /usr/bin/time (Debian package \`time\`) missing |"
  awk -v c="$(nproc)" '$7 > m { m = $7 } END { if (m > c) printf "| noise | the 1-minute load reached %s on %d cores while measuring: the machine was shared, times are noisy |\n", m, c }' "$ours_tsv"
  echo
  echo "## sharplines detect, per stage (seconds)"
  echo
  echo "| shape | points | runs | load | read | order | neighbours | rings | normals | region growing | outliers | noise | border | graph | write | total | wall | points/s | peak B/pt | B/pt over file | graph % | graph + border % |"
  echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
  for shape in "${shapes[@]}"; do
    for n in "${sizes[@]}"; do
      read -r _ _ _ wall rss bytes ld rd nb rg nm grow outl graph wr total _ _ _ _ _ _ noi ord bord <<< "$(median_ours "$shape" "$n")"
      runs=$(awk -v s="$shape" -v n="$n" '$1 == s && $2 == n' "$ours_tsv" | wc -l)
      mem=$(awk -v r="$rss" -v n="$n" -v b="$bytes" 'BEGIN { if (r == "nan") print "n/a | n/a"; else printf "%.0f | %.0f", r * 1024 / n, (r * 1024 - b) / n }')
      echo "| $shape | $(pretty_n "$n") | $runs | $ld | $(fmt "$rd") | $(fmt "$ord") | $(fmt "$nb") | $(fmt "$rg") | $(fmt "$nm") | $(fmt "$grow") | $(fmt "$outl") | $(fmt "$noi") | $(fmt "$bord") | $(fmt "$graph") | $(fmt "$wr") | $(fmt "$total") | $(fmt "$wall") | $(awk -v n="$n" -v w="$wall" 'BEGIN { printf "%.0f", n / w }') | $mem | $(awk -v g="$graph" -v t="$total" 'BEGIN { printf "%.1f", 100 * g / t }') | $(awk -v g="$graph" -v b="$bord" -v t="$total" 'BEGIN { printf "%.1f", 100 * (g + b) / t }') |"
    done
  done
  echo
  echo "## Graph stages (seconds, the report's \`stages[]\`)"
  echo
  echo "The six graph stages of the paper; *graph* is the report's \`timings.graph\`; *other* = graph"
  echo "minus the six stages: what runs between them, i.e. the border lines (chained and joined when"
  echo "an open scan has border points) and the automatic n and d; *border* is the per-point border"
  echo "test (\`detect_border\`, run on every cloud before G_closed), not part of graph."
  echo
  echo "| shape | points | G_all | G_extended | G_pruned_mst | G_pruned_branches | G_closed | G_smooth | sum | other | graph | border |"
  echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
  for shape in "${shapes[@]}"; do
    for n in "${sizes[@]}"; do
      read -r -a f <<< "$(median_ours "$shape" "$n")"
      sum=$(awk -v a="${f[16]}" -v b="${f[17]}" -v c="${f[18]}" -v d="${f[19]}" -v e="${f[20]}" -v g="${f[21]}" 'BEGIN { print a + b + c + d + e + g }')
      other=$(awk -v g="${f[13]}" -v s="$sum" 'BEGIN { print g - s }')
      echo "| $shape | $(pretty_n "$n") | $(fmt "${f[16]}") | $(fmt "${f[17]}") | $(fmt "${f[18]}") | $(fmt "${f[19]}") | $(fmt "${f[20]}") | $(fmt "${f[21]}") | $(fmt "$sum") | $(fmt "$other") | $(fmt "${f[13]}") | $(fmt "${f[24]:-nan}") |"
    done
  done
  echo
  echo "## The localisation (issue 20: under 10% of the whole detect at 1M points)"
  echo
  echo "The report's \`localise\` seconds, inside G_smooth: *fit*, the localisation itself"
  echo "(\`localise_lines\`: each vertex onto its fitted faces' intersection); *on data*, the step after"
  echo "it that keeps the lines on the points (on_data.hpp); *geometry*, the curves' faces,"
  echo "dihedral angles and convexity it feeds (curve_geometry.hpp: the cloud's orientation);"
  echo "*all*, those and the sharpness check's second part. Percentages of the report's total."
  echo
  echo "| shape | points | fit | on data | geometry | all | total | fit % | all % |"
  echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|"
  pct() { awk -v a="$1" -v t="$2" 'BEGIN { if (t > 0 && a == a + 0) printf "%.1f", 100 * a / t; else print "nan" }'; }
  for shape in "${shapes[@]}"; do
    for n in "${sizes[@]}"; do
      read -r -a f <<< "$(median_ours "$shape" "$n")"
      echo "| $shape | $(pretty_n "$n") | $(fmt "${f[25]:-nan}") | $(fmt "${f[26]:-nan}") | $(fmt "${f[27]:-nan}") | $(fmt "${f[28]:-nan}") | $(fmt "${f[15]}") | $(pct "${f[25]:-nan}" "${f[15]}") | $(pct "${f[28]:-nan}" "${f[15]}") |"
    done
  done
  echo
  echo "## Peers: normal estimation alone, k = 20"
  echo
  if [ $quick -eq 1 ]; then
    echo "Not run (\`--quick\`)."
  else
    echo "PCL: \`pcl::NormalEstimationOMP\` + \`pcl::search::KdTree\` (bench/peers/pcl_normals.cpp);"
    echo "Open3D: \`PointCloud.estimate_normals(KDTreeSearchParamKNN(20))\` (bench/peers/open3d_normals.py,"
    echo "Debian's python3-open3d); floor: nanoflann k = 20 queries + a 3x3 PCA per point with OpenMP"
    echo "(bench/peers/floor_normals.cpp). Seconds, median of the same runs as above."
    echo
    echo "| shape | points | sharplines wall | PCL | ratio | Open3D | ratio | floor | ratio |"
    echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|"
    for shape in "${shapes[@]}"; do
      for n in "${sizes[@]}"; do
        read -r _ _ _ wall _ <<< "$(median_ours "$shape" "$n")"
        row="| $shape | $(pretty_n "$n") | $(fmt "$wall")"
        for p in "${peers[@]}"; do
          if [ -z "${peer_cmd[$p]:-}" ]; then row="$row | not installed | -"; continue; fi
          s=$(median_peer "$shape" "$n" "$p")
          if [ -z "$s" ]; then row="$row | failed | -"; continue; fi
          row="$row | $(fmt "$s") | $(awk -v w="$wall" -v s="$s" 'BEGIN { printf "%.2f", w / s }')"
        done
        echo "$row |"
      done
    done
  fi
  echo
  echo "## Targets (issue 6), reported, not asserted"
  echo
  echo "| target | shape | measured | |"
  echo "|---|---|---|---|"
  wall_of() { median_ours "$1" "$2" | awk '{ print $4 }'; }
  has_size() { printf '%s\n' "${sizes[@]}" | grep -qx "$1"; }
  for shape in "${shapes[@]}"; do
    if has_size 1000000 && [ -n "${peer_cmd[pcl]:-}" ] && s=$(median_peer "$shape" 1000000 pcl) && [ -n "$s" ]; then
      awk -v w="$(wall_of "$shape" 1000000)" -v s="$s" -v sh="$shape" 'BEGIN { r = w / s; printf "| whole detect on 1M <= 0.5 x PCL normals | %s | %.2f x (%.2f s / %.2f s) | %s |\n", sh, r, w, s, r <= 0.5 ? "met" : "not met" }'
    else
      echo "| whole detect on 1M <= 0.5 x PCL normals | $shape | not measured | - |"
    fi
  done
  for shape in "${shapes[@]}"; do
    if has_size 10000000 && [ $have_time -eq 1 ]; then
      median_ours "$shape" 10000000 | awk -v sh="$shape" '{ o = ($5 * 1024 - $6) / $2; printf "| 10M completes, peak < 120 B/pt over the file | %s | completed, %.0f B/pt over the file (%.0f B/pt in all) | %s |\n", sh, o, $5 * 1024 / $2, o < 120 ? "met" : "not met" }'
    else
      echo "| 10M completes, peak < 120 B/pt over the file | $shape | not measured | - |"
    fi
  done
  for shape in "${shapes[@]}"; do
    if has_size 10000000 && has_size 1000000; then
      awk -v a="$(wall_of "$shape" 10000000)" -v b="$(wall_of "$shape" 1000000)" -v sh="$shape" 'BEGIN { r = a / b; printf "| 10M time <= 11 x 1M time | %s | %.1f x (%.1f s / %.2f s) | %s |\n", sh, r, a, b, r <= 11 ? "met" : "not met" }'
    else
      echo "| 10M time <= 11 x 1M time | $shape | not measured | - |"
    fi
  done
  for shape in "${shapes[@]}"; do
    worst="" worst_n="" worst_b=""
    for n in "${sizes[@]}"; do
      p=$(median_ours "$shape" "$n" | awk '{ printf "%.1f", 100 * $14 / $16 }')
      b=$(median_ours "$shape" "$n" | awk '{ printf "%.1f", 100 * ($14 + $25) / $16 }')
      if [ -z "$worst" ] || awk -v a="$p" -v b="$worst" 'BEGIN { exit !(a > b) }'; then worst=$p; worst_n=$n; fi
      if [ -z "$worst_b" ] || awk -v a="$b" -v b="$worst_b" 'BEGIN { exit !(a > b) }'; then worst_b=$b; fi
    done
    awk -v w="$worst" -v wb="$worst_b" -v sh="$shape" -v at="$(pretty_n "$worst_n")" -v all="${#sizes[@]}" 'BEGIN { printf "| graph (steps 2-7) < 10%% of total at every size | %s | at most %s%% (at %s; %d size(s)); with the per-point border test at most %s%% | %s |\n", sh, w, at, all, wb, w < 10 ? "met" : "not met" }'
  done
  # The comparison of two builds (scripts/compare_timings.py), measured apart: kept as it is,
  # last in the file.
  if [ -f docs/PERFORMANCE.md ]; then
    awk '/^## Two builds compared/ {keep = 1; print ""} keep' docs/PERFORMANCE.md
  fi
} > "$work/doc.md"
mkdir -p "$(dirname "$out")"
mv "$work/doc.md" "$out"
echo "wrote $out"
