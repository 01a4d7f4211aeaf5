#!/usr/bin/env bash
# Installs the Debian packages (if missing) and builds crp in Release into
# build/ (the CLI lands at build/bin/crp). Two parallel jobs: the machine has 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
