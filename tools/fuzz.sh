#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for
# FUZZ_SECONDS (default 60) from a seed corpus. A crash, a hang (over 10 s
# on one input) or an abort from a broken invariant fails the run and leaves
# the input in build-fuzz/.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=${FUZZ_SECONDS:-60}
build="$root/build-fuzz"
"$root/tools/setup.sh"
CXX=clang++ CC=clang cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTIREFIT_FUZZ=ON -DTIREFIT_BUILD_TESTS=OFF -DTIREFIT_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" --target csv_fuzzer spec_fuzzer number_fuzzer tir_fuzzer ttc_fuzzer mat_fuzzer

corpus="$build/corpus"
mkdir -p "$corpus/csv" "$corpus/spec" "$corpus/number" "$corpus/tir" "$corpus/ttc" "$corpus/mat"
# Inputs that once failed, kept as seeds.
cp "$root"/tests/fuzz/corpus/csv/* "$corpus/csv/"
head -c 2000 "$root/datasets/beckman-ferrari-fx.csv" > "$corpus/csv/beckman-head.csv"
printf 'x,"y ""q""",z\r\n1,2e5,-.5\r\n+3,4.,5E-3\r\n\r\n' > "$corpus/csv/quoted.csv"
printf 'a,b\n1,2\n\n3,4\n' > "$corpus/csv/blank.csv"
printf 'A=9.5:9.75:0.125,B=30.5:31.5:0.125,P=2.25:2.5:0.125' > "$corpus/spec/grid"
printf 'b0=1.65,b2=1688,b4=229' > "$corpus/spec/start"
printf 'x:slip_ratio,fz:FZ,y:fx' > "$corpus/spec/columns"
for number in -581.997162746031 +.5e-3 1. 1e309 1e-400 0x10 inf nan 1e 12345678901234567890123 \
    -2667.8051056205836 0.0029999999999999996 9007199254740993 -0.20000000000000001; do
  printf '%s' "$number" > "$corpus/number/$number"
done

cp "$root"/tests/data/tir/*.tir "$corpus/tir/"
cp "$root"/tests/fuzz/corpus/ttc/* "$corpus/ttc/"
head -c 3000 "$root/datasets/mf61-rig-run.dat" > "$corpus/ttc/rig-run-head.dat"
# Small runs as matio and scipy write them, MAT 5 and compressed 7.
cp "$root"/tests/fuzz/corpus/mat/* "$corpus/mat/"

cd "$build"
for fuzzer in csv_fuzzer spec_fuzzer number_fuzzer tir_fuzzer ttc_fuzzer mat_fuzzer; do
  dir=${fuzzer%_fuzzer}
  max_len=4096
  if [[ $fuzzer == tir_fuzzer ]]; then max_len=30000; fi  # whole property files
  echo "fuzzing $fuzzer for ${seconds}s"
  status=0
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    "./$fuzzer" -max_total_time="$seconds" -timeout=10 -max_len="$max_len" -print_final_stats=1 \
    "$corpus/$dir" > "$fuzzer.log" 2>&1 || status=$?
  grep -E "^(Done|stat::number_of_executed_units|SUMMARY)" "$fuzzer.log" || true
  if ((status != 0)); then
    tail -40 "$fuzzer.log"
    echo "$fuzzer failed (exit $status); see $build/$fuzzer.log" >&2
    exit 1
  fi
done
