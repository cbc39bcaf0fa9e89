#!/usr/bin/env bash
# The build without the optional STEP component (OpenCASCADE), as on a machine that lacks it:
# configured with -DSHARPLINES_STEP=OFF in ./build-nostep, only the tool and the CAD tests are
# built and run (`.step` must then be a one-line error, exit 2, nothing written; DXF still works).
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build-nostep}
# The same compiler cache as scripts/build.sh: the library's objects are those of ./build.
launcher=(); command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release -DSHARPLINES_STEP=OFF -DSHARPLINES_BENCH=OFF "${launcher[@]}" > "$dir.log" 2>&1 ||
  { tail -40 "$dir.log"; exit 1; }
cmake --build "$dir" -j"$(nproc)" --target sharplines_cli test_cad_cli test_fit
ctest --test-dir "$dir" --output-on-failure -j"$(nproc)" -R "CadCli|Fit"
