#!/bin/sh
# Checkpoints on several MPI ranks (docs/parallel.md, section 5): a run on N ranks extended by
# `fipsph resume` continues the run that did not stop, within the PPE tolerance
# (compare_ranks.py: the checkpoint holds every particle gathered in global-id order, not the
# solver's kept preconditioner), whether it is resumed on N ranks or on one, and a one-rank
# checkpoint resumed on N ranks does too.
#   mpi_resume_case.sh FIPSPH PYTHON COMPARE_RANKS_PY WORKDIR RANKS "MPIEXEC FLAGS" T1 T2 [--set K=V ...]
set -u
fipsph=$1 python=$2 compare=$3 work=$4 ranks=$5 mpiexec=$6 t1=$7 t2=$8
shift 8
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; for f in *.txt; do echo "--- $f"; cat "$f"; done; exit 1; }
many() { $mpiexec -np "$ranks" "$fipsph" "$@"; }
many run "$@" --set time.end="$t2" --out whole --quiet > whole.txt 2>&1 || fail "the whole $ranks-rank run failed"
many run "$@" --set time.end="$t1" --out part --quiet > part.txt 2>&1 || fail "the first part failed"
grep -q "extend with: fipsph resume" part.txt || fail "no checkpoint named in the $ranks-rank summary"
[ -f part/checkpoint.bin ] || fail "the $ranks-rank run wrote no checkpoint"
cp -a part part_on_one
"$fipsph" run "$@" --set time.end="$t1" --out one_part --quiet > one_part.txt 2>&1 || fail "the one-rank part failed"
many resume part --set time.end="$t2" --quiet > resume.txt 2>&1 || fail "resume on $ranks ranks failed"
"$fipsph" resume part_on_one --set time.end="$t2" --quiet > resume_one.txt 2>&1 || fail "resume on one rank failed"
many resume one_part --set time.end="$t2" --quiet > resume_from_one.txt 2>&1 || fail "resume of a one-rank checkpoint failed"
grep -q "^resumed_from_step:\|resumed_from_step" part/manifest.yaml || fail "the resumed manifest names no checkpoint"
ls -d ./*.partial-* > /dev/null 2>&1 && fail "a staging folder was left behind"
for pair in "part $ranks" "part_on_one 1" "one_part $ranks"; do
  set -- $pair
  echo "== $1 (resumed on $2 rank(s)) against the whole run"
  "$python" "$compare" whole "$ranks" "$1" "$2" 1e-6 1e-4 > "compare_$1.txt" 2>&1 || fail "$1: not the answer of the run that did not stop"
  grep -v "finite at" "compare_$1.txt"
done
echo "ok: checkpoints on $ranks ranks resume on $ranks and on one rank, and a one-rank checkpoint on $ranks"
