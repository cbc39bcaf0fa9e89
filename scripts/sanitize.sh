#!/usr/bin/env bash
# Builds the library, the tool and the tests with AddressSanitizer + UndefinedBehaviorSanitizer
# (gcc, -O1: the sanitizers need the code close to the source, and -O0 would make the
# end-to-end tests too slow) in ./build-asan, and runs the whole test suite under them.
# Any sanitizer report fails the run. Usage: scripts/sanitize.sh [build dir] [extra cmake args]
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build-asan}
shift || true
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/scripts/lsan_occt.supp}  # OpenCASCADE's static registries
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
mkdir -p "$dir"
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
  -DSHARPLINES_SANITIZE=ON -DSHARPLINES_BENCH=OFF "$@" > "$dir/configure.log" 2>&1 || { cat "$dir/configure.log"; exit 1; }
cmake --build "$dir" -j"$(nproc)"
# Generous timeouts: instrumented code is several times slower than the Release build.
ctest --test-dir "$dir" --output-on-failure -j"$(nproc)" --timeout 600
