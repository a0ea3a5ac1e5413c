#!/bin/sh
# Checkpoint and resume are bit-identical: a run continued from its checkpoint gives the same
# diagnostics.csv (every column but the timings), the same frames byte for byte and the same
# .pvd as the run that did not stop (docs/output.md, "checkpoints and resume").
#   resume_case.sh FIPSPH SAME_RUN_PY WORKDIR MODE SCENE T1 T2 [--set K=V ...]
# MODE extend:    run to time.end = T1, then `resume --set time.end=T2`
#      interrupt: run to T2, SIGINT once it has written its second frame, then `resume`
#      kill:      run to T2 with a checkpoint every T1 / 2 of simulated time, kill -9 once the
#                 staging folder has a checkpoint, then `resume` the staging folder
# and compare with one run to T2.
set -u
fipsph=$1 same=$2 work=$3 mode=$4 scene=$5 t1=$6 t2=$7
shift 7
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; for f in *.txt; do echo "--- $f"; cat "$f"; done; exit 1; }
"$fipsph" run "$scene" "$@" --set time.end="$t2" --out whole --quiet > whole.txt 2>&1 || fail "the whole run failed"
case $mode in
  extend)
    "$fipsph" run "$scene" "$@" --set time.end="$t1" --out part --quiet > part.txt 2>&1 || fail "the first part failed"
    grep -q "extend with: fipsph resume" part.txt || fail "no resume hint in the summary"
    "$fipsph" resume part --set time.end="$t2" --quiet > resume.txt 2>&1 || fail "resume failed"
    ;;
  interrupt)
    "$fipsph" run "$scene" "$@" --set time.end="$t2" --set output.checkpoint_wall_seconds=0 --out part --quiet \
      > part.txt 2>&1 &
    pid=$!
    i=0
    # stepping: its second frame is on disk (frames are written as they come; diagnostics.csv
    # only every 100 rows or 5 s, which a short run on a fast machine never reaches)
    until ls part.partial-*/frames/*_000001.vtu > /dev/null 2>&1 ||
          [ "$(cat part.partial-*/diagnostics.csv 2>/dev/null | wc -l)" -ge 3 ]; do
      i=$((i + 1))
      [ $i -le 900 ] || { kill -9 $pid; fail "the run did not start stepping within 90 s"; }
      sleep 0.1
    done
    kill -s INT $pid
    wait $pid
    rc=$?
    [ "$rc" = 130 ] || fail "exit code $rc after SIGINT, expected 130"
    grep -q "continue with: fipsph resume" part.txt || fail "no resume hint after the interrupt"
    "$fipsph" resume part --quiet > resume.txt 2>&1 || fail "resume failed"
    ;;
  kill)
    every=$(python3 -c "print($t1 / 2)")
    "$fipsph" run "$scene" "$@" --set time.end="$t2" --set output.checkpoint_every="$every" --out part --quiet \
      > part.txt 2>&1 &
    pid=$!
    i=0
    until ls part.partial-*/checkpoint.bin > /dev/null 2>&1; do
      i=$((i + 1))
      [ $i -le 900 ] || { kill -9 $pid; fail "no checkpoint within 90 s"; }
      sleep 0.1
    done
    kill -9 $pid
    wait $pid
    staging=$(ls -d part.partial-*)
    [ ! -e part ] || fail "the killed run published its folder"
    "$fipsph" resume "$staging" --quiet > resume.txt 2>&1 || fail "resume of $staging failed"
    [ ! -e "$staging" ] || fail "the staging folder is still there after the resume"
    ;;
  *) fail "unknown mode $mode" ;;
esac
grep -q "resumed from the checkpoint at t = " resume.txt || fail "the summary does not say where it resumed"
grep -q '^status: "completed"' part/manifest.yaml || fail "the resumed run's manifest is not completed"
python3 "$same" same-run whole part > compare.txt 2>&1 || fail "the resumed run differs from the whole run"
cat compare.txt
