#!/bin/bash
# The hard cases (docs/cases.md 3.2-3.4) with each interface treatment from identical
# initial particles, then their figures. One command:
#
#   experiments/hard_cases/run.sh ci    RUN_ROOT [FIGURE_DIR]   # CI sizes, about 3 min
#   experiments/hard_cases/run.sh paper RUN_ROOT [FIGURE_DIR]   # paper sizes: many hours (below)
#
# A run whose output directory already exists is not repeated (delete it to rerun). Runs that
# break are kept (the guard publishes them) and drawn up to their break. FIGURE_DIR defaults to
# RUN_ROOT/figures; docs/figures holds the paper-size set. Needs ./build/fipsph (./quickstart.sh).
# Paper sizes: drop full.yaml at d = 0.02 m (d = 0.01 m would take about 5 h per treatment on
# one core; pass DROP_D=0.01 to run it), bubbles scene.yaml (d = 0.005 m, 51,200 particles, 1 s),
# gas-liquid dam break scene.yaml (H = 10 m, d = 0.25 m, 25,800 fluid particles, 10 s). With the
# bounded DS and FIP's flux-balance row the runs no longer break early: the dam break at
# d = 0.25 m reached 1.9 s in 37 min with FIP on a loaded core (dt 7e-4 s), so the paper set
# takes many hours.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
mode=${1:?usage: run.sh ci|paper RUN_ROOT [FIGURE_DIR]}
root=${2:?usage: run.sh ci|paper RUN_ROOT [FIGURE_DIR]}
figs=${3:-$root/figures}
bin=${FIPSPH:-$top/build/fipsph}
exp=$top/experiments
mkdir -p "$root"

case $mode in
  ci)    drop=("$exp/oscillating_drop/scene.yaml"); bub=("$exp/rising_bubbles/ci.yaml")
         gl=("$exp/gas_liquid_dam_break/ci.yaml" --set output.every=0.5) ;;
  paper) D=${DROP_D:-0.02}
         drop=("$exp/oscillating_drop/full.yaml" --set resolution=$D --set "lattice.origin=[$(python3 -c "print($D/2)"),$(python3 -c "print($D/2)")]")
         bub=("$exp/rising_bubbles/scene.yaml"); gl=("$exp/gas_liquid_dam_break/scene.yaml") ;;
  *) echo "run.sh: mode must be ci or paper, got '$mode'" >&2; exit 2 ;;
esac

treatment() {  # the --set options of one treatment
  case $1 in
    plain_ia) echo "--set interface.model=plain_multiphase --set interface.options.interface_coefficient=interface_aware" ;;
    *) echo "--set interface.model=$1" ;;
  esac
}

run() {  # case-prefix treatment scene-and-options...
  local name=$1 m=$2; shift 2
  local out="$root/${name}_$m"
  if [ -d "$out" ]; then echo "kept $out"; return; fi
  echo "running $out"
  # a run that breaks exits non-zero by design; its output is published all the same
  # shellcheck disable=SC2046
  "$bin" run "$@" $(treatment "$m") --out "$out" --quiet > "$out.log" 2>&1 || true
  tail -n 1 "$out.log"
}

for m in plain_multiphase fip; do run drop "$m" "${drop[@]}"; done
for m in plain_multiphase fip; do run bubbles "$m" "${bub[@]}"; done
for m in single_phase fip plain_multiphase plain_ia; do run gl "$m" "${gl[@]}"; done
/usr/bin/python3 "$here/plot_hard_cases.py" "$figs" "$root"
