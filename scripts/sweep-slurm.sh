#!/usr/bin/env bash
# A paper Section 6 sweep (docs/experiments.md) as a Slurm job array: task i
# of N runs `crp experiment EXPERIMENT --shard i/N` into its own JSON-lines
# file; a requeued or resubmitted task resumes its file (rows already there
# are not run again). Not run in CI. After the array:
#   crp experiment merge OUTDIR/shard-*.jsonl -o OUTDIR/EXPERIMENT.jsonl
#   python3 scripts/plot-experiments.py OUTDIR/EXPERIMENT.jsonl -o OUTDIR
#
# Submit (the paper's full Fig. 11 grid, 32 shards, 2 GB each):
#   sbatch --array=0-31 --cpus-per-task=1 --mem=8G --time=24:00:00 \
#     --export=ALL,EXP=fig11,OUT=$PWD/runs/fig11,SHARDS=32 scripts/sweep-slurm.sh
# Extra crp experiment options go in ARGS, e.g. ARGS="--seeds 1:20 --time-limit 400".
# A case may use up to --max-memory (default: half the node's RAM): ask Slurm
# for at least that (--mem), or pass ARGS="--max-memory 6G".
#SBATCH --job-name=crp-experiment
#SBATCH --output=crp-experiment-%A_%a.log
#SBATCH --requeue
set -euo pipefail
: "${EXP:?set EXP=fig11|fig12|fig13|badcase}" "${OUT:?set OUT=output directory}"
: "${SHARDS:=${SLURM_ARRAY_TASK_COUNT:-1}}"
task=${SLURM_ARRAY_TASK_ID:-0}
crp=${CRP:-${SLURM_SUBMIT_DIR:-.}/build/bin/crp}
mkdir -p "$OUT"
# shellcheck disable=SC2086  # ARGS is a list of options
exec "$crp" experiment "$EXP" ${ARGS:-} --progress --shard "$task/$SHARDS" -o "$OUT/shard-$task.jsonl"
