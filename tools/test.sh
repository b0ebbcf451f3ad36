#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds with warnings as
# errors, runs every test, builds and runs the find_package example against
# an installed tirefit, then builds and runs the suite again under
# AddressSanitizer + UndefinedBehaviorSanitizer, and fuzzes the parsers.
#
#   tools/test.sh                 everything (what CI runs): also 60 s of
#                                 fuzzing per target (tools/fuzz.sh)
#   tools/test.sh --no-sanitize   skip the sanitizer and fuzz stages
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
sanitize=1
for argument in "$@"; do
  case "$argument" in
    --no-sanitize) sanitize=0 ;;
    *) echo "usage: tools/test.sh [--no-sanitize]" >&2; exit 2 ;;
  esac
done
jobs=$(nproc)

stage() { echo; echo "==== $* ===="; }

"$root/tools/setup.sh"

stage "build (Release, -Wall -Wextra -Werror)"
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DTIREFIT_WERROR=ON >/dev/null
cmake --build "$root/build" -j "$jobs"

stage "tests"
ctest --test-dir "$root/build" -j "$jobs" --output-on-failure

stage "installed package: find_package(tirefit) from an outside project"
prefix="$root/build/install-test"
rm -rf "$prefix" "$root/build/example" "$root/build/example-tir" "$root/build/example-plot"
cmake --install "$root/build" --prefix "$prefix" >/dev/null
# The installed binary reads the data installed beside it (found from where
# it runs, not from the configure-time prefix or the source tree).
(cd / && "$prefix/bin/tirefit" fit --seeding=none --format=json) |
  grep -q "\"path\": \"$prefix/share/tirefit/datasets/beckman-ferrari-fx.csv\"" ||
  { echo "installed tirefit does not read its installed data" >&2; exit 1; }
cmake -S "$root/docs/examples/fit_beckman" -B "$root/build/example" -G Ninja \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build/example"
"$root/build/example/fit_beckman" "$root/datasets/beckman-ferrari-fx.csv"
cmake -S "$root/docs/examples/fit_tir" -B "$root/build/example-tir" -G Ninja \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build/example-tir"
"$root/build/example-tir/fit_tir" "$root/tests/data/tir/MagicFormula61_Paramerters.tir" \
  "$root/build/example-tir/fitted.tir"
# The plot component: PLplot is loaded when the first figure is drawn.
cmake -S "$root/docs/examples/plot_beckman" -B "$root/build/example-plot" -G Ninja \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build/example-plot"
mkdir -p "$root/build/example-plot/figures"
"$root/build/example-plot/plot_beckman" "$root/datasets/beckman-ferrari-fx.csv" \
  "$root/build/example-plot/figures"
for figure in y-vs-x y-residuals-vs-x y-residuals-vs-fz; do
  for extension in svg png; do
    [[ -s "$root/build/example-plot/figures/$figure.$extension" ]] ||
      { echo "plot_beckman drew no $figure.$extension" >&2; exit 1; }
  done
done

if ((sanitize)); then
  stage "build (AddressSanitizer + UndefinedBehaviorSanitizer)"
  cmake -S "$root" -B "$root/build-asan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DTIREFIT_WERROR=ON -DTIREFIT_SANITIZE=ON -DTIREFIT_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build "$root/build-asan" -j "$jobs"
  stage "tests under ASan + UBSan"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$root/build-asan" -j "$jobs" --output-on-failure
  stage "fuzzing (libFuzzer, ASan + UBSan)"
  "$root/tools/fuzz.sh"
fi
