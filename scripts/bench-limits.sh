#!/usr/bin/env bash
# The time-limit benchmark of docs/performance.md ("Scene oracle searches"):
# every registered solver on one large scene with `crp scene solve
# --time-limit`, by two crp binaries side by side (the same scene, made by
# the NEW binary). Prints one markdown row per solver and binary: status,
# expansions, the plan's time_s, the oracle build, and the whole command's
# wall time (/usr/bin/time), the plan's paths written included. A limit
# holds when wall - limit stays under 0.5 s (docs/solvers.md, "Limits").
#   bash scripts/bench-limits.sh OLD_CRP NEW_CRP [OBJECTS] [EXITS] [SECONDS] [SEED]
# e.g. bash scripts/bench-limits.sh /tmp/crp-prev build/bin/crp 100 2 5 1
set -euo pipefail
old=${1:?old crp binary}
new=${2:?new crp binary}
objects=${3:-100}
exits=${4:-2}
limit=${5:-5}
seed=${6:-1}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scene="$work/scene.json"
"$new" scene gen --setting SRN --objects "$objects" --exits "$exits" --seed "$seed" -o "$scene" 2>/dev/null

run() {  # binary solver label -> one markdown row
  local bin=$1 solver=$2 label=$3
  /usr/bin/time -f "%e" -o "$work/wall" "$bin" scene solve "$scene" --solver "$solver" \
    --time-limit "$limit" -o "$work/plan.json" 2>/dev/null || true
  python3 - "$work/plan.json" "$(cat "$work/wall")" "$limit" "$solver" "$label" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
wall, limit = float(sys.argv[2]), float(sys.argv[3])
print(f'| {sys.argv[4]} | {sys.argv[5]} | {d["status"]} | {d.get("expanded", 0)} | {d["time_s"]:.2f} | '
      f'{d["oracle"]["build_s"]:.2f} | {wall:.2f} | {wall - limit:+.2f} |')
PY
}

echo "SRN scene, $objects objects, $exits exits, seed $seed, --time-limit $limit"
echo
echo "| solver | binary | status | expanded | time_s | build_s | wall s | wall - limit |"
echo "|---|---|---|---|---|---|---|---|"
for s in astar dp greedy lookahead beam mcts voronoi; do
  run "$old" "$s" old
  run "$new" "$s" new
done
