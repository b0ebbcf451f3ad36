#!/usr/bin/env bash
# Every benchmark with its scipy/numpy peer, in one run:
#   bench/run.sh            (about 6 minutes on 2 cores)
# Builds tirefit (Release) in build-bench/, makes the data with `tirefit
# synth`, runs the Google Benchmark binaries and bench/peers/peers.py on the
# same files and starts, and prints tirefit/peer ratios against the targets
# (bench/report.py). Raw results: build-bench/results/.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build-bench"
out="$build/results"
data="$build/data"
"$root/tools/setup.sh"
# pandas is a peer only here, not a dependency of the build or the tests.
if ! dpkg-query -W -f='${Status}' python3-pandas 2>/dev/null | grep -q "install ok installed"; then
  sudo=(); if [[ $(id -u) -ne 0 ]]; then sudo=(sudo); fi
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends \
    python3-pandas >/dev/null
fi
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DTIREFIT_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" >/dev/null
mkdir -p "$out" "$data"
rm -f "$out"/*.json "$out"/*.jsonl

tirefit="$build/apps/tirefit"
cp "$root/datasets/beckman-ferrari-fx.csv" "$data/beckman-336.csv"
# Beckman's 21 slips x 60 000 loads (0.125 N .. 7500 N) = 1.26 M rows.
"$tirefit" synth --out="$data/beckman-1m.csv" --ranges=fz=0.125:7500:0.125 2>/dev/null
# A 1 M-row TTC run file (21 channels, 172 MB, seeded) for the rig-data rows.
/usr/bin/python3 "$root/bench/peers/make_ttc.py" --out="$data/rig-1m.dat"
# The MF 5.2 Fy0 case: 100 000 rows from bench/peers/mf_fy0.py, so that
# scipy and tirefit read the same file.
mf52_tir="$root/tests/data/tir/MagicFormula52_Paramerters.tir"
/usr/bin/python3 "$root/bench/peers/mf_fy0.py" synth --tir="$mf52_tir" --out="$data/mf52-fy0-100k.csv" \
  --rows=100000 >/dev/null
export TIREFIT_BENCH_DATA="$data"

echo "tirefit benchmarks ..." >&2
# Five repetitions each; the report takes the fastest, as it takes the best
# of the peers' repetitions.
run_benchmark() {  # binary filter output
  "$build/bench/$1" --benchmark_filter="$2" --benchmark_repetitions=5 --benchmark_format=json \
    --benchmark_out="$out/$3.json" --benchmark_out_format=json >/dev/null 2>&1
}
run_benchmark grid_benchmark . grid
run_benchmark ingest_benchmark . ingest
run_benchmark mf_fit_benchmark . mf-fit
# One fit per process: peak RSS only grows.
for fit in small_336_analytic small_336_autodiff large_1m_analytic_cholesky \
           large_1m_analytic_qr large_1m_autodiff_cholesky; do
  run_benchmark fit_benchmark "/$fit/" "fit-$fit"
done

# The CLI once on the TTC file, as a user runs it (read, convert, a
# one-iteration fit, report): wall time, peak RSS and minor faults of the
# whole process, five runs (the report takes the fastest). The fit stops
# unconverged (exit 1), and time(1) notes that on a line of its own.
for run in 1 2 3 4 5; do
  /usr/bin/time -a -o "$out/process.jsonl" \
    -f '{"bench": "process", "what": "ttc_fit", "seconds": %e, "max_rss_kb": %M, "minor_faults": %R}' \
    "$tirefit" fit --model=magic-trick --columns=x:SA,fz:FZ,y:FY --data="$data/rig-1m.dat" \
    --seeding=none --max-iterations=1 >/dev/null 2>&1 || true
done

echo "scipy/numpy peers ..." >&2
peers() {  # numpy as a user gets it: without the OpenBLAS core override
  env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE /usr/bin/python3 "$root/bench/peers/peers.py" "$@"
}
seed_grid="A=9.5:9.75:0.125,B=30.5:31.5:0.125,P=2.25:2.5:0.125"
grid128="A=9.5:9.75:0.0078125,B=30.5:31.5:0.0078125,P=2.25:2.5:0.0078125"
{
  peers fit --data="$data/beckman-336.csv" --start=9.625,31,2.375 --repeat=50
  peers fit --data="$data/beckman-1m.csv" --start=9.625,31,2.375 --repeat=3
  peers grid --data="$data/beckman-336.csv" --grid="$seed_grid" --repeat=20
  peers grid --data="$data/beckman-1m.csv" --grid="$seed_grid" --repeat=2
  peers grid --data="$data/beckman-336.csv" --grid="$grid128"
  peers grid --data="$data/beckman-336.csv" --grid="$grid128" --mode=shared
  peers ingest --data="$data/beckman-1m.csv" --repeat=3
  # The numpy Fy0 against MFeval's values first (exit 1 beyond 1e-9 of the
  # peak), then scipy's fits of it.
  /usr/bin/python3 "$root/bench/peers/mf_fy0.py" check --ref-dir="$root/tests/data/mfeval-ref" \
    --tir-dir="$root/tests/data/tir"
  /usr/bin/python3 "$root/bench/peers/mf_fy0.py" fit --tir="$mf52_tir" --data="$data/mf52-fy0-100k.csv" \
    --perturb=0.10 --methods=lm,trf --repeat=5
} > "$out/peers.jsonl"

echo "tirefit grid and fit once per process ..." >&2
# The CLI as a user runs it (issue 8): `tirefit grid` and `tirefit fit` on
# the 1.26 M-row file with their defaults, one run per process, five
# processes each; the report takes the fastest time each reports (its
# --format=json "seconds": the search or the fit, the work the benchmarks
# time), against the warm benchmark of the same work.
run_benchmark fit_benchmark "/large_1m_cli_defaults$" "fit-large_1m_cli_defaults"
for run in 1 2 3 4 5; do
  for command in grid fit; do
    "$tirefit" "$command" --data="$data/beckman-1m.csv" --format=json 2>/dev/null |
      /usr/bin/python3 -c 'import json, sys
print(json.dumps({"bench": "cli", "command": sys.argv[1], "seconds": json.load(sys.stdin)["seconds"]}))' \
        "$command"
  done
done > "$out/cli.jsonl"

/usr/bin/python3 "$root/bench/report.py" "$out"

# As users run it: whole processes, wall against wall (issue 8).
echo "end to end and a programme of small fits ..." >&2
/usr/bin/python3 "$root/bench/peers/end_to_end.py" --tirefit="$tirefit" --data="$data/beckman-1m.csv" \
  >"$out/end-to-end.jsonl"
/usr/bin/python3 "$root/bench/peers/batch_loop.py" --tirefit="$tirefit" --dir="$data/programme" \
  --files=1000 >"$out/batch.jsonl"
