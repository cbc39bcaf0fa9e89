#!/usr/bin/env bash
# The Python module installed as the README says, with pip, into a fresh virtual environment
# that sees Debian's packages (numpy): `pip install --no-build-isolation .`, then imported from
# elsewhere and run on the cube. (Debian's pip refuses to install into the system python, PEP
# 668; a venv with --system-site-packages is the documented way.) CI runs it.
set -euo pipefail
cd "$(dirname "$0")/.."
venv=$(realpath -m "${1:-build/pip-venv}")
rm -rf "$venv"
/usr/bin/python3 -m venv --system-site-packages "$venv"
"$venv/bin/pip" install --no-build-isolation --no-index -q .
cd /tmp
"$venv/bin/python" -c "import sharplines; s = sharplines.generate('cube'); r = sharplines.detect(s.points); \
print('pip install:', sharplines.__file__, r); assert len(r.lines) == 12 and r.report['lines']['cycles'] == 5"
