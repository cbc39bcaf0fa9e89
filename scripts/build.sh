#!/usr/bin/env bash
# Configures and builds sharplines (Release) in ./build, with all cores.
#   scripts/build.sh [--target T]... [CMAKE_ARGS...]
# Without --target: everything (library, tool, tests, benchmarks); with it, only those targets
# and what they need (scripts/example.sh builds the tool alone). The configure step always has
# the same options, so ./build holds one configuration whatever is built first: after the
# example, scripts/test.sh builds the rest in the same folder with the same configuration.
# The configure log goes to build.log (printed with its path on failure); the build shows
# CMake's progress and every compiler message.
set -euo pipefail
cd "$(dirname "$0")/.."
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --target) [ $# -ge 2 ] || { echo "build.sh: --target needs a name" >&2; exit 2; }; targets+=(--target "$2"); shift 2 ;;
    *) break ;;
  esac
done
# ccache (Debian's, installed by install-deps.sh) when present: the build without STEP of CI
# (scripts/test_without_step.sh) then recompiles only what differs.
launcher=(); command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" "$@" > build.log 2>&1 ||
  { tail -40 build.log; echo "build.sh: configuring failed, whole log in $PWD/build.log" >&2; exit 1; }
cmake --build build -j"$(nproc)" "${targets[@]}"
