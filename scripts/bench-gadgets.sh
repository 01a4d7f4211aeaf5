#!/usr/bin/env bash
# Reduced formulas (the paper's Section 4 gadgets, docs/reduction.md) solved
# exactly by two crp binaries side by side, for docs/performance.md ("Key
# routes"). Each spec "VARS CLAUSES SEED" is generated with `crp mpsat gen`,
# reduced with `crp reduce --abstract` and decided with `crp mpsat solve`
# (CryptoMiniSat), all by the NEW binary; then each binary runs `crp solve`
# (astar, its defaults) with the same limit. Prints one markdown row per
# formula: gadget variables, objects, SAT/UNSAT, the threshold T, and per
# binary status, lower bound, cost, expansions and time.
#   bash scripts/bench-gadgets.sh OLD_CRP NEW_CRP SECONDS "V C S" ["V C S" ...]
# e.g. bash scripts/bench-gadgets.sh /tmp/crp-prev build/bin/crp 60 "13 26 4" "9 27 1"
set -euo pipefail
old=${1:?old crp binary}
new=${2:?new crp binary}
limit=${3:?seconds per solve}
shift 3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

row() {  # plan.json -> "status | lower bound | cost | expanded | s"
  python3 - "$1" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
print(f'{d["status"]} | {d["lower_bound"]:.2f} | {d["cost"]:.2f} | {d["expanded"]} | {d["time_s"]:.2f}')
PY
}

echo "| formula | gadget vars | objects | SAT | T | old: status | lb | cost | expanded | s | new: status | lb | cost | expanded | s |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for spec in "$@"; do
  set -- $spec
  name="v$1-c$2-s$3"
  "$new" mpsat gen --vars "$1" --clauses "$2" --seed "$3" -o "$work/$name.cnf" >/dev/null 2>&1
  "$new" reduce "$work/$name.cnf" --abstract "$work/$name.json" >/dev/null 2>&1
  # mpsat solve exits 10 (SAT) or 20 (UNSAT) by contract (docs/mpsat.md).
  sat=$({ "$new" mpsat solve "$work/$name.cnf" 2>/dev/null || true; } | awk '/^s /{print $2}')
  info=$(python3 -c "import json,sys; d=json.load(open(sys.argv[1])); m=d['meta']; print(m['vars'], '|', len(d['objects']), '|', sys.argv[2], '|', '%.2f' % m['threshold'])" "$work/$name.json" "$sat")
  "$old" solve "$work/$name.json" --time-limit "$limit" -o "$work/old.json" 2>/dev/null
  "$new" solve "$work/$name.json" --time-limit "$limit" -o "$work/new.json" 2>/dev/null
  echo "| $name | $info | $(row "$work/old.json") | $(row "$work/new.json") |"
done
