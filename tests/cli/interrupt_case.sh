#!/bin/sh
# A run stopped by a signal (SIGINT, SIGTERM, SIGHUP) finishes its step, writes its last frame
# and a manifest with status interrupted, says so on stderr and exits 128 + the signal number.
#   interrupt_case.sh FIPSPH WORKDIR SIGNAL EXPECTED_RC
set -u
fipsph=$1 work=$2 sig=$3 expect=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; echo "--- stderr"; cat err.txt; exit 1; }
"$fipsph" run --set time.end=100 --out run --quiet > out.txt 2> err.txt &
pid=$!
# signal once the run is stepping: its staging folder exists after set-up, its first
# diagnostics row a step later
i=0
until [ "$(cat run.partial-*/diagnostics.csv 2>/dev/null | wc -l)" -ge 3 ]; do
  i=$((i + 1))
  [ $i -le 600 ] || { kill -9 $pid; fail "the run did not start stepping within 60 s"; }
  sleep 0.1
done
kill -s "$sig" $pid
wait $pid
rc=$?
[ "$rc" = "$expect" ] || fail "exit code $rc, expected $expect"
grep -q "^fipsph: interrupted by SIG$sig at t = " err.txt || fail "no 'interrupted by SIG$sig' line"
grep -q '^status: "interrupted"' run/manifest.yaml || fail "manifest status is not interrupted"
grep -q "^reason: \"interrupted by SIG$sig at t = " run/manifest.yaml || fail "manifest reason"
[ "$(ls run/frames | wc -l)" -ge 2 ] || fail "the last frame is missing"
echo "ok: SIG$sig -> exit $rc, manifest interrupted"
