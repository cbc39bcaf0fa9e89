#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang (ASan + UBSan) in ./build-fuzz and fuzzes
# each for a set time, starting from its seeds in tests/fuzz_corpus/<name>/.
#   scripts/fuzz.sh [seconds per target, default 60] [target names, default all]
# New inputs go to build-fuzz/corpus/<name>/ (the seeds are never modified); a crash, leak,
# timeout or out-of-memory leaves its input in build-fuzz/artifacts/ and fails the run.
# Make every such input a regression test (tests/io or tests/e2e) once it is fixed.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
dir=${FUZZ_BUILD_DIR:-build-fuzz}
bash scripts/install-deps.sh
mkdir -p "$dir"
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
  -DCMAKE_CXX_COMPILER=clang++ -DSHARPLINES_FUZZ=ON -DSHARPLINES_TESTS=OFF -DSHARPLINES_BENCH=OFF \
  > "$dir/configure.log" 2>&1 || { cat "$dir/configure.log"; exit 1; }
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for src in fuzz/fuzz_*.cpp; do n=$(basename "$src" .cpp); targets+=("${n#fuzz_}"); done
fi
cmake --build "$dir" -j"$(nproc)" --target "${targets[@]/#/fuzz_}"
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
mkdir -p "$dir/artifacts"
failed=()
for t in "${targets[@]}"; do
  mkdir -p "$dir/corpus/$t"
  echo "== fuzz_$t for ${seconds}s"
  # -malloc_limit_mb: a reader that believes a header count and allocates for it is a bug.
  if ! "$dir/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=512 \
       -max_len=65536 -print_final_stats=1 -artifact_prefix="$dir/artifacts/$t-" \
       "$dir/corpus/$t" "tests/fuzz_corpus/$t" > "$dir/fuzz_$t.log" 2>&1; then
    tail -60 "$dir/fuzz_$t.log"
    failed+=("$t")
  else
    grep -E "^(stat::number_of_executed_units|stat::new_units_added|#[0-9]+.*DONE)" "$dir/fuzz_$t.log" || true
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: failures in: ${failed[*]} (inputs in $dir/artifacts/)"
  exit 1
fi
echo "fuzz: ${#targets[@]} targets, ${seconds}s each, no failure"
