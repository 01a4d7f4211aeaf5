#!/usr/bin/env bash
# The hard random 3-exit family of docs/performance.md ("Exact solving at
# scale"), solved by two crp binaries side by side on the same instances:
# `crp gen abstract --preset hard` (docs/formats.md#generator) makes them
# with the NEW binary, and each binary runs `crp solve` (astar) on each with
# the same limit. Prints one markdown row per instance: status, expansions,
# stored states, peak table bytes, bytes per state and time.
#   bash scripts/bench-hard.sh OLD_CRP NEW_CRP [SIZES] [SEEDS] [SECONDS]
# e.g. bash scripts/bench-hard.sh /tmp/crp-prev build/bin/crp "40 50 60" "1 2 3 4 5" 60
set -euo pipefail
old=${1:?old crp binary}
new=${2:?new crp binary}
sizes=${3:-"40 50 60"}
seeds=${4:-"1 2 3 4 5"}
limit=${5:-60}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

row() {  # plan.json -> "status | expanded | stored | MiB | B/state | s"
  python3 - "$1" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
st = max(d.get("stored", 0), 1)
print(f'{d["status"]} | {d["expanded"]} | {d["stored"]} | {d["peak_bytes"] / 2**20:.1f} | '
      f'{d["peak_bytes"] / st:.0f} | {d["time_s"]:.2f}')
PY
}

echo "| n | seed | old: status | expanded | stored | MiB | B/state | s | new: status | expanded | stored | MiB | B/state | s |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for n in $sizes; do
  for s in $seeds; do
    inst="$work/h$n-$s.json"
    "$new" gen abstract --preset hard --objects "$n" --seed "$s" -o "$inst" 2>/dev/null
    "$old" solve "$inst" --time-limit "$limit" -o "$work/old.json" 2>/dev/null
    "$new" solve "$inst" --time-limit "$limit" -o "$work/new.json" 2>/dev/null
    echo "| $n | $s | $(row "$work/old.json") | $(row "$work/new.json") |"
  done
done
