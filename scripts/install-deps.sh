#!/usr/bin/env bash
# Installs, from Debian 12's packages, whatever the build and the tests need and this machine
# lacks. Run as root (or with sudo). Does nothing when everything is there.
set -euo pipefail
packages=(g++ cmake make pkg-config libeigen3-dev libnanoflann-dev libcli11-dev nlohmann-json3-dev
          libstb-dev liblzf-dev libgtest-dev libbenchmark-dev libomp-dev
          libembree-dev              # Embree 3: the scanner simulator's rays (sample --scan)
          ccache                     # scripts/build.sh's compiler cache
          clang libclang-rt-14-dev   # clang: the libFuzzer targets (scripts/fuzz.sh)
          nodejs chromium            # the viewer page: npm fetches three.js at build time; browser tests
          # STEP output (optional component sharplines_step) and its tests; libtbb-dev: the
          # library file OpenCASCADE's CMake targets name; python3-ezdxf: the DXF read back
          libocct-foundation-dev libocct-modeling-data-dev libocct-modeling-algorithms-dev
          libocct-data-exchange-dev libtbb-dev python3-ezdxf
          # the interop tests open our files with the real tools (tests/e2e/test_interop.cpp)
          pcl-tools python3-vtk9
          # the Python module (python/) and its tests; matplotlib: examples/python's figure
          pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib
          python3-venv python3-pip   # pip install . into a venv (scripts/test_pip.sh)
         )
# SHARPLINES_FREECAD=1: also FreeCAD (freecadcmd, headless), which a test opens the DXF and STEP
# output with (skipped without it): about 175 packages, so only on request.
if [ "${SHARPLINES_FREECAD:-0}" = 1 ]; then packages+=(freecad-python3); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# npm comes with some builds of nodejs (NodeSource's); Debian's nodejs needs its npm package.
command -v npm > /dev/null || missing+=(npm)
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q "${missing[@]}"
fi
