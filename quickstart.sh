#!/usr/bin/env bash
# fipsph quick start: install what is missing (Debian 12 packages only), build (Release), then
#   ./quickstart.sh run [fipsph run options]   run the built-in default scene (dam break)
#   ./quickstart.sh test [ctest options]       run the whole test suite
set -euo pipefail
cd "$(dirname "$0")"

packages=(build-essential cmake pkg-config
          trilinos-all-dev libptscotch-dev mpi-default-dev   # Trilinos' CMake config needs all three
          libeigen3-dev libboost-dev catch2 libfmt-dev libyaml-cpp-dev
          libmuparser-dev                                     # expressions in scene files
          python3-matplotlib)                                 # figures (docs/, experiments/)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "quickstart: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build -j "$jobs" >> build.log 2>&1 || { tail -50 build.log; exit 1; }

what="${1:-run}"
[ $# -gt 0 ] && shift
case "$what" in
  run)  exec ./build/fipsph run --out runs/dam_break "$@" ;;
  test) exec ctest --test-dir build --output-on-failure -j "$jobs" "$@" ;;
  *)    echo "usage: ./quickstart.sh run|test [options]" >&2; exit 2 ;;
esac
