#!/usr/bin/env bash
# A paper Section 6 sweep (docs/experiments.md) on one machine with GNU
# parallel: the sweep is split into N shards (`crp experiment ... --shard i/N`,
# a stable split by case), one job per shard, each appending to its own
# JSON-lines file (a rerun resumes every shard where it stopped), then
# `crp experiment merge` joins them and scripts/plot-experiments.py draws the
# figures.
#
# usage: scripts/sweep-parallel.sh EXPERIMENT OUTDIR [JOBS [SHARDS]] [-- crp experiment options...]
#   e.g. scripts/sweep-parallel.sh fig12 runs/fig12 2 4 -- --objects 5:20:5 --seeds 1:5 --time-limit 60
# Environment: CRP (default build/bin/crp), NICE (default 10).
set -euo pipefail
if [ $# -lt 2 ]; then
  sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
fi
exp=$1 out=$2
shift 2
jobs=2 shards=""
if [ $# -gt 0 ] && [ "$1" != "--" ]; then jobs=$1; shift; fi
if [ $# -gt 0 ] && [ "$1" != "--" ]; then shards=$1; shift; fi
[ $# -gt 0 ] && [ "$1" = "--" ] && shift
shards=${shards:-$jobs}
here=$(cd "$(dirname "$0")/.." && pwd)
crp=${CRP:-$here/build/bin/crp}
nice_level=${NICE:-10}
command -v parallel >/dev/null || { echo "sweep-parallel: GNU parallel is not installed (scripts/install-deps.sh)" >&2; exit 2; }
mkdir -p "$out"
start=$(date +%s)
# --halt now,fail=1: a usage error in one shard stops the others at once.
seq 0 $((shards - 1)) | parallel --jobs "$jobs" --halt now,fail=1 --line-buffer \
  nice -n "$nice_level" "$crp" experiment "$exp" "$@" --shard "{}/$shards" -o "$out/shard-{}.jsonl"
"$crp" experiment merge "$out"/shard-*.jsonl -o "$out/$exp.jsonl"
echo "sweep-parallel: $exp: $(wc -l <"$out/$exp.jsonl") rows in $out/$exp.jsonl, $(( $(date +%s) - start )) s wall"
# Debian's python3-matplotlib is seen by /usr/bin/python3 (another python3
# may come first in PATH).
for py in /usr/bin/python3 python3; do
  if "$py" -c 'import matplotlib' 2>/dev/null; then
    "$py" "$here/scripts/plot-experiments.py" "$out/$exp.jsonl" -o "$out"
    break
  fi
done
