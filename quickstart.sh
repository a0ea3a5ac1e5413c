#!/usr/bin/env bash
# fipsph quick start: install what is missing (Debian 12 packages only), build (Release), then
#   ./quickstart.sh run [fipsph ablate options]
#                                              the three interface treatments side by side on the
#                                              built-in two-phase drop: runs/quickstart/ablation.md,
#                                              .csv and the figure ablation.png
#   ./quickstart.sh run dam_break [fipsph run options]
#                                              the built-in single-phase dam break
#   ./quickstart.sh test [ctest options]       run the whole test suite, then the scene-reader and
#                                              I/O tests (the fuzz test among them) again, built
#                                              with AddressSanitizer + UBSan (build-sanitize/)
set -euo pipefail
cd "$(dirname "$0")"

packages=(build-essential cmake pkg-config
          trilinos-all-dev libptscotch-dev mpi-default-dev   # Trilinos' CMake config needs all three
          libeigen3-dev libboost-dev catch2 libfmt-dev libyaml-cpp-dev
          mpi-default-bin                                     # mpiexec: the 2-rank tests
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
  run)
    if [ "${1:-}" = dam_break ]; then
      shift
      exec ./build/fipsph run --out runs/dam_break "$@"
    fi
    # single phase, plain multiphase and FIP on identical particles (about 30 s on two cores)
    ./build/fipsph ablate --out runs/quickstart --quiet "$@"
    if [ -f runs/quickstart/ablation.png ]; then
      echo "quickstart: the ablation's figure is runs/quickstart/ablation.png (its table runs/quickstart/ablation.md);"
      echo "  made by: ./build/fipsph ablate --out runs/quickstart && /usr/bin/python3 experiments/ablation/plot_ablation.py runs/quickstart"
    fi
    ;;
  test)
    ctest --test-dir build --output-on-failure -j "$jobs" "$@"
    # The code that reads untrusted input (scene files, --set) under the sanitizers. The other
    # tests link Trilinos, whose MPI start-up the leak checker reports: run them sanitized by hand
    # with ASAN_OPTIONS=detect_leaks=0 (docs/testing.md).
    # build type "Sanitize": no -O flags (-O0), the fastest to compile of the sanitized builds
    cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Sanitize -DFIPSPH_SANITIZE=ON > build-sanitize.log 2>&1 \
      || { cat build-sanitize.log; exit 1; }
    cmake --build build-sanitize -j "$jobs" --target scene_tests io_tests >> build-sanitize.log 2>&1 \
      || { tail -50 build-sanitize.log; exit 1; }
    UBSAN_OPTIONS=print_stacktrace=1 ./build-sanitize/tests/scene_tests
    UBSAN_OPTIONS=print_stacktrace=1 ./build-sanitize/tests/io_tests
    ;;
  *)    echo "usage: ./quickstart.sh run [dam_break]|test [options]" >&2; exit 2 ;;
esac
