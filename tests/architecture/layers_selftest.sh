#!/usr/bin/env bash
# Self-test of scripts/check_layers.py (docs/architecture.md, include rules):
# on a copy of the source tree it must accept the tree as it is, and reject
# each deliberately wrong include below with a message naming the file.
#   layers_selftest.sh PYTHON SOURCE_DIR WORK_DIR
set -uo pipefail
PY=$1; SRC=$2; WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK" || exit 2
for d in common instances sequencing geometry reduction verify bench cli scripts; do
  cp -r "$SRC/$d" "$WORK/$d"
done
"$PY" "$WORK/scripts/check_layers.py" "$WORK" > "$WORK/clean.txt" || {
  echo "layers selftest: the unmodified tree is rejected:"; cat "$WORK/clean.txt"; exit 1; }
fail=0
inject() {  # inject FILE INCLUDE EXPECTED-SUBSTRING
  local f="$WORK/$1" backup="$WORK/.backup"
  cp "$f" "$backup"
  printf '%s\n' "$2" >> "$f"
  if "$PY" "$WORK/scripts/check_layers.py" "$WORK" > "$WORK/out.txt"; then
    echo "layers selftest: '$2' in $1 was NOT rejected"; fail=1
  elif ! grep -qF "$3" "$WORK/out.txt"; then
    echo "layers selftest: '$2' in $1 rejected without naming it:"; cat "$WORK/out.txt"; fail=1
  else
    echo "layers selftest: rejected as expected: $(head -n 1 "$WORK/out.txt")"
  fi
  cp "$backup" "$f"
}
inject reduction/src/reduce.cpp '#include <crp/solver.hpp>' 'reduction/src/reduce.cpp'
inject instances/model/src/model.cpp '#include <crp/problem.hpp>' 'instances/model/src/model.cpp'
inject verify/check/src/check.cpp '#include <crp/model.hpp>' 'verify/check/src/check.cpp'
inject verify/scene_check/src/scene_read.cpp '#include <crp/geometry.hpp>' 'verify/scene_check/src/scene_read.cpp'
inject sequencing/src/dp.cpp '#include <crp/geometry.hpp>' 'sequencing/src/dp.cpp'
inject geometry/src/oracle.cpp '#include "../../sequencing/src/solvers.hpp"' 'geometry/src/oracle.cpp'
exit $fail
