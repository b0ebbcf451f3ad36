#!/bin/sh
# A tire programme's manifest in N shards run by GNU parallel (Debian's
# `parallel`), then one summary joined from theirs: the summary one
# `tirefit batch` process would have written.
#
#   batch-parallel.sh MANIFEST.csv N SUMMARY.csv [parallel's options]
#
# Locally, N shards share the cores (give each --threads with TIREFIT_THREADS).
# Across machines, add parallel's --sshlogin (e.g. --sshlogin=8/node1,8/node2):
# the manifest, the data and the outputs must then be on storage every
# machine sees under the same paths, and tirefit on each machine's PATH.
# Each shard writes SUMMARY's directory/shard-K.csv; the exit code is the
# worst of the rows' (0 all fitted, 1 a fit failed, 2 bad input).
set -eu
manifest=$1
shards=$2
summary=$3
shift 3
tirefit=${TIREFIT:-tirefit}
dir=$(dirname "$summary")
last=$((shards - 1))
# A shard whose rows failed exits non-zero after writing its summary; the
# merge below reports those rows (and refuses a shard that wrote none).
parallel "$@" "$tirefit" batch --manifest="$manifest" --shard={}/"$shards" \
  --threads="${TIREFIT_THREADS:-1}" --summary="$dir/shard-{}.csv" --noprogress ">/dev/null" \
  ::: $(seq 0 "$last") || true
exec "$tirefit" batch --manifest="$manifest" --summary="$summary" \
  --merge="$(seq -s, -f "$dir/shard-%g.csv" 0 "$last")"
