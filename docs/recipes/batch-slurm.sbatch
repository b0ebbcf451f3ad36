#!/bin/bash
# One shard of a tire programme's manifest per task of a Slurm job array.
#
#   jobid=$(sbatch --parsable --export=ALL,MANIFEST=programme.csv batch-slurm.sbatch)
#   sbatch --dependency=afterany:$jobid --export=ALL,MANIFEST=programme.csv,MERGE=1 \
#     --array=0 batch-slurm.sbatch
#
# The first submits 64 shards (--array below, or sbatch --array=0-N-1: the
# shard count is the array's); task K writes shard-K.csv. The second runs
# once the array has ended (afterany: also when a shard failed) and joins the
# shards' summaries into programme-summary.csv, in manifest order; it refuses
# a set of shards that lacks a row or holds one twice (remove the shard-*.csv
# of an earlier run first). The manifest's paths are read from the directory
# sbatch was run in.
#SBATCH --job-name=tirefit-batch
#SBATCH --array=0-63
#SBATCH --cpus-per-task=4
#SBATCH --output=tirefit-batch-%a.log
set -eu
: "${MANIFEST:?give the manifest: sbatch --export=ALL,MANIFEST=programme.csv}"
tirefit=${TIREFIT:-tirefit}
if [[ -n "${MERGE:-}" ]]; then
  exec "$tirefit" batch --manifest="$MANIFEST" --summary="${SUMMARY:-programme-summary.csv}" \
    --merge="$(ls shard-*.csv | paste -sd, -)"
fi
exec "$tirefit" batch --manifest="$MANIFEST" --shard="$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" \
  --threads="${SLURM_CPUS_PER_TASK:-0}" --summary="shard-$SLURM_ARRAY_TASK_ID.csv" --noprogress
