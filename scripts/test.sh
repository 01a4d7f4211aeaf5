#!/usr/bin/env bash
# The README's test command: install, build (Release) and run every test
# through ctest. CI (.ci/run) calls exactly this script.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j2 --timeout 900
