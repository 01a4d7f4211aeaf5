#!/usr/bin/env bash
# Behaviour lock for refactors (docs/architecture.md, "Changing the house"):
# runs the README's commands and those of scripts/demo.sh on shipped inputs,
# records each command's exit code, stdout, stderr and output files, blanks
# what legitimately varies (timings, and the absolute paths of this run), and
# compares the transcript byte for byte with tests/cli/golden.txt.
#   golden.sh CRP SOURCE_DIR WORK_DIR           compare (exit 1 on a difference)
#   golden.sh CRP SOURCE_DIR WORK_DIR --update  rewrite tests/cli/golden.txt
set -uo pipefail
CRP=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")  # absolute: the script works in WORK
SRC=$2
WORK=$3
MODE=${4:-compare}
GOLDEN="$SRC/tests/cli/golden.txt"
D="$SRC/instances/data"
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 2
OUT="$WORK/transcript.txt"
: > "$OUT"

# Timings and paths: every "time_s"-like JSON number, "N s"/"N ms" in text,
# "time_s=..." pairs, and the source/work directories.
normalise() {
  sed -E \
    -e "s#$WORK#<work>#g" -e "s#$SRC#<src>#g" \
    -e 's/("([a-z_]*time[a-z_]*|[a-z_]*_s|[a-z_]*seconds|wall[a-z_]*)"): *-?[0-9.eE+-]+/\1: <t>/g' \
    -e 's/((time|wall|build|solve|check|total)[a-z_]*=)[0-9.eE+-]+( ?m?s)?/\1<t>/g' \
    -e 's/[0-9]+(\.[0-9]+)?(e-?[0-9]+)? ?(ms|s)\b/<t>/g'
}

run() {  # run NAME CMD... : one transcript entry
  local name=$1; shift
  "$@" > "$WORK/.out" 2> "$WORK/.err"
  local rc=$?
  { echo "=== $name (exit $rc)"; echo "--- stdout"; normalise < "$WORK/.out"
    echo "--- stderr"; normalise < "$WORK/.err"; } >> "$OUT"
}

file() {  # file PATH : the file's normalised text, or its checksum for binaries
  local f=$1
  if [ ! -e "$f" ]; then echo "=== file $f: missing" >> "$OUT"; return; fi
  case "$f" in
    *.png) echo "=== file $f: png $(wc -c < "$f" | tr -d ' ') bytes" >> "$OUT" ;;
    *.svg) echo "=== file $f: svg sha256 $(normalise < "$f" | sha256sum | cut -c1-16)" >> "$OUT" ;;
    *.big.json) echo "=== file $f: json sha256 $(normalise < "$f" | sha256sum | cut -c1-16)" >> "$OUT" ;;
    *) { echo "=== file $f"; normalise < "$f"; } >> "$OUT" ;;
  esac
}

# README: the short tour (abstract instances).
run solvers "$CRP" solvers
run solve-astar "$CRP" solve "$D/fig-example.json" --solver astar -o plan.json; file plan.json
run check "$CRP" check "$D/fig-example.json" plan.json
run solve-lookahead "$CRP" solve "$D/fig-example.json" --solver lookahead:k=3 --seed 7 --time-limit 10 -o la.json; file la.json
run solve-mcts "$CRP" solve "$D/greedy-trap.json" --solver mcts --seed 3 -o mcts.json; file mcts.json
run solve-beam "$CRP" solve "$D/greedy-trap.json" --solver beam -o beam.json; file beam.json
run solve-dp "$CRP" solve "$D/greedy-trap.json" --solver dp -o dp.json; file dp.json
run pddl "$CRP" export pddl "$D/fig-example.json" domain.pddl problem.pddl; file domain.pddl; file problem.pddl
run gen-abstract "$CRP" gen abstract --preset hard --objects 30 --seed 4 -o hard30.big.json; file hard30.big.json
run gen-abstract-bad "$CRP" gen abstract --preset hard --req-prob 2 -o bad.json; file bad.json
run solve-bad-solver "$CRP" solve "$D/fig-example.json" --solver nosuch
run solve-missing "$CRP" solve "$WORK/none.json"
# scripts/demo.sh, steps 1-4: the Fig. 4 formula through the reduction.
F="$D/fig4.cnf"
run mpsat-check "$CRP" mpsat check "$F"
run mpsat-solve "$CRP" mpsat solve "$F"
run mpsat-render "$CRP" mpsat render "$F" -o emb.svg; file emb.svg
run reduce "$CRP" reduce "$F" --abstract fig4.json --svg fig4.svg; file fig4.json; file fig4.svg
run reduce-2 "$CRP" reduce "$F" --abstract fig4-2.json --exits 2; file fig4-2.json
run solve-fig4 "$CRP" solve fig4.json --solver astar --seed 1 -o fig4-plan.json; file fig4-plan.json
run check-fig4 "$CRP" check fig4.json fig4-plan.json
run decode "$CRP" reduce "$F" --abstract fig4.json --decode fig4-plan.json
run plan-for "$CRP" reduce "$F" --abstract fig4.json --plan-for sat --plan fwd.json; file fwd.json
run verify "$CRP" verify reduction "$F" --exits both --no-progress --report verify.json; file verify.json
run verify-random "$CRP" verify reduction --random 20 --vars-max 3 --seed 1 --no-progress
# scripts/demo.sh, step 5, and the README's geometric example.
S="$D/scene-srn15-2exits.json"
run scene-gen "$CRP" scene gen --setting SRN --objects 15 --exits 2 --seed 2 -o srn15.json
run scene-same cmp srn15.json "$S"
run scene-info "$CRP" scene info "$S"
run scene-astar "$CRP" solve "$S" --solver astar -o exact.json; file exact.json
run scene-greedy "$CRP" solve "$S" --solver greedy -o greedy.json; file greedy.json
run scene-check "$CRP" check "$S" exact.json --report exact-check.json; file exact-check.json
run scene-check-greedy "$CRP" check "$S" greedy.json
run render "$CRP" render "$S" exact.json -o exact.png; file exact.png
run render-svg "$CRP" render "$S" greedy.json -o greedy.svg; file greedy.svg
# docs/experiments.md: the bad-case family (paper Section 6.1), a rerun that
# resumes (nothing to append), the scene it solves.
run experiment-badcase "$CRP" experiment badcase --objects 1:2 -o badcase.jsonl
run experiment-resume "$CRP" experiment badcase --objects 1:2 -o badcase.jsonl
run badcase-gen "$CRP" scene gen --setting badcase --repeat 2 -o badcase2.json; file badcase2.json

# scripts/demo.sh, step 6: the Fig. 4 gadgets as a scene to scale (large
# files: checksums of their normalised text).
run gadget-scene "$CRP" reduce "$F" --scene fig4-scene.big.json --plan-for sat --plan fig4-scene-plan.big.json
file fig4-scene.big.json; file fig4-scene-plan.big.json
run gadget-check "$CRP" check fig4-scene.big.json fig4-scene-plan.big.json
run gadget-decode "$CRP" reduce "$F" --scene fig4-scene.big.json --decode fig4-scene-plan.big.json

if [ "$MODE" = "--update" ]; then
  cp "$OUT" "$GOLDEN"
  echo "golden: wrote $GOLDEN ($(wc -l < "$GOLDEN") lines)"
  exit 0
fi
if diff -u "$GOLDEN" "$OUT" > "$WORK/golden.diff"; then
  echo "golden: transcript identical ($(wc -l < "$OUT") lines)"
  exit 0
fi
echo "golden: the transcript differs from tests/cli/golden.txt:"
head -n 80 "$WORK/golden.diff"
exit 1
