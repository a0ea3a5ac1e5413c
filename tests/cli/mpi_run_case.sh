#!/bin/sh
# `fipsph run` on several MPI ranks (docs/parallel.md, "output"): one run folder with one
# diagnostics.csv, one .pvd, one gathered .vtu per frame and a manifest with the rank count;
# the one-rank answer to what the PPE tolerance allows (compare_ranks.py); bit-identical when
# run again on as many ranks (checkpoints and resume: mpi_resume_case.sh).
#   mpi_run_case.sh FIPSPH PYTHON COMPARE_RANKS_PY SAME_DIAGNOSTICS_PY WORKDIR RANKS "MPIEXEC FLAGS"
#                   "TOLERANCES" [SCENE] [--set K=V ...]
# TOLERANCES: compare_ranks.py's, "TOLERANCE PARTICLE_TOLERANCE [REST]".
set -u
fipsph=$1 python=$2 compare=$3 same=$4 work=$5 ranks=$6 mpiexec=$7 tolerances=$8
shift 8
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; for f in *.txt; do echo "--- $f"; cat "$f"; done; exit 1; }
"$fipsph" run "$@" --out one --quiet > one.txt 2>&1 || fail "the one-rank run failed"
# shellcheck disable=SC2086  # the flags are words
$mpiexec -np "$ranks" "$fipsph" run "$@" --out many --quiet > many.txt 2>&1 || fail "the $ranks-rank run failed"
$mpiexec -np "$ranks" "$fipsph" run "$@" --out again --quiet > again.txt 2>&1 || fail "the second $ranks-rank run failed"
[ "$(grep -c '^completed:' many.txt)" -eq 1 ] || fail "the summary is not printed once (by the first rank)"
ls -d ./*.partial-* > /dev/null 2>&1 && fail "a staging folder was left behind"
[ "$(ls one/frames | wc -l)" -eq "$(ls many/frames | wc -l)" ] || fail "not one frame file per output time"
# shellcheck disable=SC2086
"$python" "$compare" one 1 many "$ranks" $tolerances > compare.txt 2>&1 || fail "not the one-rank answer"
cat compare.txt
"$python" "$same" same-run many again > same.txt 2>&1 || fail "not bit-identical on $ranks ranks"
cat same.txt
echo "ok: $ranks ranks give the one-rank answer, bit-identical when run again"
