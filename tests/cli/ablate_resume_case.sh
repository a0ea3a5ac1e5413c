#!/bin/sh
# An ablation stopped part-way is continued as a whole by `fipsph resume DIR`: interrupted
# (SIGINT during its first treatment) or killed (kill -9 during its second), the continued
# ablation finishes every treatment, writes ablation.csv/md anew with every row completed, and
# each treatment's run is the same as in an ablation that did not stop (every diagnostics
# column but the timings, tests/tools/same_diagnostics.py).
#   ablate_resume_case.sh FIPSPH SAME_RUN_PY SCENE WORKDIR
set -u
fipsph=$1 same=$2 scene=$3 work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; for f in *.txt; do echo "--- $f"; cat "$f"; done; exit 1; }
models=plain_multiphase,fip
set -- --models $models --set time.end=2 --set output.checkpoint_every=0.05 --quiet
wait_for() {
  i=0
  until ls $1 > /dev/null 2>&1; do
    i=$((i + 1))
    [ $i -le 900 ] || fail "nothing matching $1 within 90 s"
    sleep 0.1
  done
}
"$fipsph" ablate "$scene" "$@" --out whole > whole.txt 2>&1 || fail "the whole ablation failed"

"$fipsph" ablate "$scene" "$@" --out int > int.txt 2>&1 &
pid=$!
wait_for "int/plain_multiphase.partial-*/checkpoint.bin"
kill -s INT $pid
wait $pid
[ $? = 130 ] || fail "the interrupted ablation did not exit 130"
grep -q "^plain_multiphase,1,0," int/ablation.csv || fail "ablation.csv does not show plain_multiphase unfinished"
grep -q "^fip," int/ablation.csv && fail "fip ran after the interrupt"
grep -q "continue the ablation with: fipsph resume int" int.txt || fail "no resume hint after the interrupt"
"$fipsph" resume int --quiet > int_resume.txt 2>&1 || fail "resume of the interrupted ablation failed"

"$fipsph" ablate "$scene" "$@" --out kill > kill.txt 2>&1 &
pid=$!
wait_for "kill/fip.partial-*/checkpoint.bin"
kill -9 $pid
wait $pid
"$fipsph" resume kill --quiet > kill_resume.txt 2>&1 || fail "resume of the killed ablation failed"

for a in int kill; do
  for m in plain_multiphase fip; do
    grep -q "^$m,1,1," $a/ablation.csv || fail "$a/ablation.csv: $m is not completed"
    python3 "$same" same-run whole/$m $a/$m > compare.txt 2>&1 || fail "$a/$m differs from the ablation that did not stop"
  done
  ls -d $a/*.partial-* > /dev/null 2>&1 && fail "$a: a staging folder was left behind"
  grep -q "interrupted" $a/ablation.md && fail "$a/ablation.md still says interrupted"
done
"$fipsph" resume int --set time.end=3 > out.txt 2>&1
[ $? = 2 ] && grep -q "an ablation is continued as it was recorded" out.txt || fail "resume --set of an ablation was not refused"
echo "ok: an interrupted and a killed ablation continued to the same runs"
