#!/usr/bin/env bash
# Installs every Debian package that tirefit's build, tests and benchmarks
# need. Idempotent: installs only what is missing, and runs apt-get update
# only then. libmetis-dev and libgfortran-12-dev: Ceres's solver back ends are
# linked from their static archives (cmake/StaticArchives.cmake).
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config
  libceres-dev libeigen3-dev libgflags-dev libgoogle-glog-dev
  libgtest-dev libgmock-dev libbenchmark-dev nlohmann-json3-dev libfast-float-dev
  libplplot-dev plplot-driver-cairo libmatio-dev zlib1g-dev
  python3 python3-numpy python3-scipy
  parallel libjemalloc-dev
  libmetis-dev libgfortran-12-dev
  clang libclang-rt-14-dev
)

missing=()
for package in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$package")
done
if ((${#missing[@]} == 0)); then
  exit 0
fi

sudo=()
if [[ $(id -u) -ne 0 ]]; then sudo=(sudo); fi
echo "tirefit setup: installing ${missing[*]}" >&2
"${sudo[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends \
  "${missing[@]}" >/dev/null
