#!/usr/bin/env bash
# Runs one libFuzzer target of tests/fuzz on a seed corpus drawn from
# instances/data (docs/testing.md). A counted run (-runs) with a fixed seed is
# deterministic; findings are written to BUILD/fuzz-findings/TARGET/.
#   run.sh BUILD_DIR TARGET RUNS [extra libFuzzer flags...]
set -euo pipefail
BUILD=$1; TARGET=$2; RUNS=$3; shift 3
SRC=$(cd "$(dirname "$0")/../.." && pwd)
CORPUS="$BUILD/fuzz-corpus/$TARGET"
FINDINGS="$BUILD/fuzz-findings/$TARGET"
mkdir -p "$CORPUS" "$FINDINGS"
case "$TARGET" in
  abstract|check) cp "$SRC"/instances/data/fig-example.json "$SRC"/instances/data/greedy-trap.json "$CORPUS"/ ;;
  mpsat) cp "$SRC"/instances/data/*.cnf "$CORPUS"/ ;;
  scene|scene_check) cp "$SRC"/instances/data/scene-*.json "$CORPUS"/ ;;
  import) printf '30\n2\n4\n100 100\n100 130\n245 130\n245 100\n4\n400 400\n545 400\n545 430\n400 430\n4\n0 0\n0 1000\n1000 1000\n1000 0\n' > "$CORPUS/mini.txt" ;;
  *) echo "run.sh: unknown target '$TARGET'" >&2; exit 2 ;;
esac
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1:suppressions=$SRC/tests/sanitize/ubsan.supp}
"$BUILD/bin/fuzz_$TARGET" -seed=1 -runs="$RUNS" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$FINDINGS/" "$@" "$CORPUS"
