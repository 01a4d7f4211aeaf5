#!/usr/bin/env bash
# The README's main command: install, build (Release), then run the toolkit's
# default demonstration on the paper's Fig. 4 formula (Section 4):
#   validate + decide it with CryptoMiniSat, reduce it to the gadget CRP,
#   solve the CRP exactly, replay the plan with the independent checker,
#   decode the plan back into an assignment, and verify the whole reduction
#   (3 and 2 exits) against CryptoMiniSat; then the geometric pipeline
#   (Section 3.2) on the shipped SRN-15 scene: solve exactly and greedily,
#   replay both plans with the independent RRT* checker, draw them; and the
#   Fig. 4 gadgets as a scene to scale, Lemma 1's plan replayed in geometry.
#   Outputs go to build/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
CRP=build/bin/crp
F=instances/data/fig4.cnf
OUT=build/demo
mkdir -p "$OUT"

echo; echo "== 1. the formula (paper Fig. 4): validate, decide with CryptoMiniSat, draw"
"$CRP" mpsat check "$F"
rc=0; "$CRP" mpsat solve "$F" || rc=$?
[ "$rc" -eq 10 ] || { echo "demo: expected SAT (exit 10), got exit $rc" >&2; exit 1; }
"$CRP" mpsat render "$F" -o "$OUT/fig4-embedding.svg"

echo; echo "== 2. reduce to the gadget CRP instance (Theorem 1, three exits)"
"$CRP" reduce "$F" --abstract "$OUT/fig4-crp.json" --svg "$OUT/fig4-gadgets.svg"

echo; echo "== 3. solve it exactly (astar, seed 1) and replay the plan independently"
"$CRP" solve "$OUT/fig4-crp.json" --solver astar --seed 1 -o "$OUT/fig4-plan.json"
"$CRP" check "$OUT/fig4-crp.json" "$OUT/fig4-plan.json"
"$CRP" reduce "$F" --abstract "$OUT/fig4-crp.json" --decode "$OUT/fig4-plan.json"

echo; echo "== 4. verify the reduction on this formula against CryptoMiniSat (3 and 2 exits)"
"$CRP" verify reduction "$F" --exits both --no-progress --report "$OUT/fig4-verify.json"

echo; echo "== 5. a geometric scene (instances/data/scene-srn15-2exits.json): exact vs greedy, replayed, drawn"
S=instances/data/scene-srn15-2exits.json
"$CRP" solve "$S" --solver astar -o "$OUT/srn15-exact.json"
"$CRP" solve "$S" --solver greedy -o "$OUT/srn15-greedy.json"
"$CRP" check "$S" "$OUT/srn15-exact.json" --report "$OUT/srn15-exact-check.json"
"$CRP" check "$S" "$OUT/srn15-greedy.json" --report "$OUT/srn15-greedy-check.json"
"$CRP" render "$S" "$OUT/srn15-exact.json" -o "$OUT/srn15-exact.png"
"$CRP" render "$S" "$OUT/srn15-greedy.json" -o "$OUT/srn15-greedy.png"

echo; echo "== 6. the Fig. 4 gadgets built to scale (Section 4 in real geometry): Lemma 1's plan in the scene, replayed by the RRT* checker"
"$CRP" reduce "$F" --scene "$OUT/fig4-scene.json" --plan-for sat --plan "$OUT/fig4-scene-plan.json"
"$CRP" check "$OUT/fig4-scene.json" "$OUT/fig4-scene-plan.json" --report "$OUT/fig4-scene-check.json" | tail -n 1
"$CRP" reduce "$F" --scene "$OUT/fig4-scene.json" --decode "$OUT/fig4-scene-plan.json"

echo; echo "demo: all steps passed; outputs in $OUT/"
