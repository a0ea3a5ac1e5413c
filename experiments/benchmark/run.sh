#!/bin/bash
# The benchmark (docs/performance.md), one command (about 15 min on 2 cores):
#   experiments/benchmark/run.sh OUT_DIR [FIGURE_DIR]
# Writes OUT_DIR/*.csv and *.md (the tables printed by fipsph_bench) and, through
# plot_benchmark.py, the figures bench_*.png into FIGURE_DIR (default OUT_DIR). Timings are
# wall clock: run it on an otherwise idle machine (docs/performance.md says what ran beside it).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
out=${1:?usage: run.sh OUT_DIR [FIGURE_DIR]}
figs=${2:-$out}
bench=${FIPSPH_BENCH:-$top/build/experiments/fipsph_bench}
mkdir -p "$out" "$figs"
b() { local name=$1; shift; echo "fipsph_bench $*" >&2; "$bench" "$@" --csv "$out/$name.csv" > "$out/$name.md"; }

# per-stage cost and scaling, single phase and the 1:1000 drop with plain multiphase and FIP
b stages_dam_break     stages --case dam_break  --sizes 10k,40k,160k,640k
b stages_drop_plain    stages --case drop_plain --sizes 10k,40k,160k
b stages_drop_fip      stages --case drop_fip   --sizes 10k,40k,160k
# a scene pays only for the effects it names: the dam break without viscosity, the drop's
# liquid alone (single phase) against the same liquid with its light annulus (plain multiphase)
b stages_dam_break_no_viscosity stages --case dam_break --sizes 160k --set 'effects={gravity: {g: [0.0, -9.81]}}'
b stages_drop_single   stages --case drop_plain --sizes 160k --set interface.model=single_phase
# preconditioner reuse: rebuild MueLu every k solves
for k in 1 2 5 10 20; do
  b "stages_dam_break_reuse$k" stages --case dam_break --sizes 160k --steps 40 --set solver.preconditioner_reuse=$k
done
# solver study on PPEs of real steps
b solvers_dam_break solvers --case dam_break --sizes 10k,40k --warmup 5
b solvers_dam_break_160k solvers --case dam_break --sizes 160k --warmup 5 --methods CG,BICGSTAB --preconditioners sgs,riluk,muelu
b solvers_drop_fip  solvers --case drop_fip --sizes 10k,40k --warmup 5
/usr/bin/python3 "$here/plot_benchmark.py" "$out" "$figs"
