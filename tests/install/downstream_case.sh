#!/bin/sh
# Installs fipsph from BUILD_DIR into WORK/prefix (cmake --install), builds tests/install/downstream
# against it with find_package(fipsph) and runs it on SCENE: the run folder is WORK/run, which
# the Python-reader test reads with the installed reader.
# usage: downstream_case.sh BUILD_DIR SOURCE_DIR WORK SCENE
set -eu
build=$1; src=$2; work=$3; scene=$4
rm -rf "$work/prefix" "$work/downstream-build" "$work/run"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$src/tests/install/downstream" -B "$work/downstream-build" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log" 2>&1 || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/downstream-build" > "$work/build.log" 2>&1 || { tail -40 "$work/build.log"; exit 1; }
"$work/downstream-build/downstream" "$scene" "$work/run" | tee "$work/run.log"
grep -q "^outside_continuum: completed" "$work/run.log" || { echo "downstream: the run did not complete with its own treatment"; exit 1; }
test -f "$work/run/manifest.yaml"
echo "downstream: built against $work/prefix, ran into $work/run"
