#!/bin/bash
# CTest's browser test of the viewer page (label browser; tests/CMakeLists.txt):
#   run.sh SHARPLINES_CLI WORK_DIR
# makes the cube's page twice (detect --html, and view over detect's files with --stages) and
# runs test_view.mjs on each in Debian's chromium. Exit 77 (CTest: skipped) with a line saying
# why when chromium, node, npm's puppeteer-core or the page's three.js (a build without npm) is missing.
set -u
cli=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
skip() { echo "SKIP: $*"; exit 77; }
chromium=${CHROMIUM:-/usr/bin/chromium}
[ -x "$chromium" ] || skip "no chromium at $chromium (Debian: apt-get install chromium; scripts/install-deps.sh does)"
command -v node > /dev/null || skip "no node (Debian: apt-get install nodejs npm)"
mkdir -p "$work" || exit 1
# puppeteer-core at the version of package-lock.json, installed once per lock file.
if ! cmp -s "$here/package-lock.json" "$work/package-lock.json" || [ ! -d "$work/node_modules/puppeteer-core" ]; then
  command -v npm > /dev/null || skip "no npm to install puppeteer-core (Debian: apt-get install npm)"
  cp "$here/package.json" "$here/package-lock.json" "$work/"
  if ! (cd "$work" && npm ci --ignore-scripts --no-audit --no-fund > npm.log 2>&1); then
    rm -f "$work/package-lock.json"  # tried again next time
    skip "npm ci of puppeteer-core failed (no network to the npm registry?): $(grep -m1 -i 'err' "$work/npm.log")"
  fi
fi
cp "$here/test_view.mjs" "$work/"
cd "$work" || exit 1
rm -rf stages && mkdir stages
"$cli" generate cube -o cube.ply --gt cube_gt.obj > /dev/null || exit 1
if ! "$cli" detect cube.ply -o cube_lines.obj --labels cube_labels.ply --report cube_report.json --stages stages \
     --html cube_detect.html -q 2> detect.err; then
  grep -q "viewer is not available" detect.err && skip "$(cat detect.err)"
  cat detect.err
  exit 1
fi
"$cli" view cube.ply --lines cube_lines.obj --labels cube_labels.ply --report cube_report.json --stages stages \
  -o cube_view.html || exit 1
status=0
for page in cube_detect cube_view; do
  echo "== $page.html ($(stat -c %s $page.html) bytes)"
  CHROMIUM=$chromium node test_view.mjs $page.html cube_gt.obj "shots_$page"
  rc=$?
  [ $rc -eq 77 ] && exit 77
  [ $rc -ne 0 ] && status=1
done
exit $status
