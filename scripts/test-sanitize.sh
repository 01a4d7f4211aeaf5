#!/usr/bin/env bash
# The sanitizer stage (docs/testing.md): builds crp with AddressSanitizer and
# UndefinedBehaviorSanitizer into build-asan/ and runs the whole test suite
# there. Reports stop the run (halt_on_error); the suppression files in
# tests/sanitize/ list only findings inside the packages' own code, each with
# its reason. Expects scripts/install-deps.sh to have run.
set -euo pipefail
cd "$(dirname "$0")/.."
SRC=$(pwd)
# -O1 -g1: the sanitizers' usual level, and line tables for the reports
# without full debug information (which makes the CGAL units much slower to
# compile).
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCRP_SANITIZE=ON \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG"
cmake --build build-asan -j2
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=0"
export LSAN_OPTIONS="suppressions=$SRC/tests/sanitize/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$SRC/tests/sanitize/ubsan.supp"
ctest --test-dir build-asan --output-on-failure -j2 --timeout 1800
