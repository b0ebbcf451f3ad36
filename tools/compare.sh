#!/usr/bin/env bash
# The main job: installs what is missing, builds tirefit, and runs
# `tirefit compare` (Beckman's grid, then Ceres, on the bundled Beckman data).
# Extra arguments go to `tirefit compare`.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/tools/setup.sh"
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" --target tirefit_cli >/dev/null
exec "$root/build/apps/tirefit" compare "$@"
