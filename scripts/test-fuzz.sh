#!/usr/bin/env bash
# The fuzz stage (docs/testing.md): builds the libFuzzer targets of tests/fuzz
# with clang into build-fuzz/ and gives each a short counted run (RUNS inputs,
# default 20000, fixed seed) on its seed corpus. A crash, a sanitizer report,
# an uncaught exception other than crp::InputError, or a 10 s hang fails it.
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=${1:-20000}
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCRP_FUZZ=ON -DCRP_BUILD_TESTS=OFF
TARGETS=(abstract mpsat check scene import scene_check)
cmake --build build-fuzz -j2 --target "${TARGETS[@]/#/fuzz_}"
for t in "${TARGETS[@]}"; do
  echo "== fuzz_$t: $RUNS inputs"
  bash tests/fuzz/run.sh build-fuzz "$t" "$RUNS" 2>&1 | tail -n 3
done
