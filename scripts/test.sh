#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds, extracts the light subset of the
# parts corpus (tests/e2e/test_corpus.cpp; about 5 MB of Debian packages), runs every test
# through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
bash scripts/corpus.sh --ci
ctest --test-dir build --output-on-failure -j"$(nproc)"
# Skipped tests say why (the browser tests without chromium, node or npm's packages).
grep -h "^SKIP: " build/Testing/Temporary/LastTest.log | sort -u || true
