#!/usr/bin/env bash
# The sharding recipes of docs/batch.md, run as written: GNU parallel over 4
# shards (docs/recipes/batch-parallel.sh) and a Slurm array of 3 tasks
# (docs/recipes/batch-slurm.sbatch, each task run as Slurm runs it: bash
# with SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT set). Each merged
# summary must equal the one-process summary in every column but seconds.
#   batch_recipes_test.sh TIREFIT SOURCE_DIR
set -euo pipefail
tirefit=$1
source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
export TIREFIT=$tirefit HOME=$work  # a fresh HOME: parallel's first-run notice goes there

# Ten fits: five datasets of known parameters with seeded noise, each
# fitted twice (all parameters, and A,B only), and one row of bad input.
{
  echo "id,data,model,free,json"
  for i in 1 2 3 4 5; do
    "$tirefit" synth --model=magic-trick --params=A=$((8 + i)),B=30,P=2.4 --noise=20 --seed=$i \
      --out=run$i.csv 2>/dev/null
    echo "all$i,run$i.csv,magic-trick,,all$i.json"
    echo "ab$i,run$i.csv,magic-trick,\"A,B\",ab$i.json"
  done
  echo "missing,nosuch.csv,magic-trick,,"
} >programme.csv

without_seconds() { cut -d, -f1-6,8- "$1"; }
status=0
"$tirefit" batch --manifest=programme.csv --summary=one.csv --noprogress >/dev/null || status=$?
[[ $status -eq 2 ]] || { echo "one process: exit $status, expected 2 (the missing file)"; exit 1; }
[[ $(wc -l <one.csv) -eq 12 ]] || { echo "one.csv: not 11 rows"; cat one.csv; exit 1; }

mkdir parallel
status=0
"$source/docs/recipes/batch-parallel.sh" programme.csv 4 parallel/summary.csv >/dev/null 2>parallel.err ||
  status=$?
[[ $status -eq 2 ]] || { echo "GNU parallel recipe: exit $status, expected 2"; cat parallel.err; exit 1; }
diff <(without_seconds one.csv) <(without_seconds parallel/summary.csv) ||
  { echo "GNU parallel: the merged summary differs from one process's"; exit 1; }

# As sbatch runs it from the manifest's directory: each task writes shard-K.csv.
for task in 0 1 2; do
  SLURM_ARRAY_TASK_ID=$task SLURM_ARRAY_TASK_COUNT=3 MANIFEST=programme.csv \
    bash "$source/docs/recipes/batch-slurm.sbatch" >/dev/null 2>&1 || true
done
mkdir slurm
status=0
MERGE=1 MANIFEST=programme.csv SUMMARY=slurm/summary.csv SLURM_ARRAY_TASK_ID=0 \
  bash "$source/docs/recipes/batch-slurm.sbatch" >/dev/null 2>slurm.err || status=$?
[[ $status -eq 2 ]] || { echo "Slurm recipe merge: exit $status, expected 2"; cat slurm.err; exit 1; }
diff <(without_seconds one.csv) <(without_seconds slurm/summary.csv) ||
  { echo "Slurm: the merged summary differs from one process's"; exit 1; }
echo "GNU parallel (4 shards) and Slurm (3 tasks): merged summaries equal one process's"
