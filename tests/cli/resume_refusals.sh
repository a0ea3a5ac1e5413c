#!/bin/sh
# `fipsph resume` refuses, with exit code 1 and a message naming the folder and the reason,
# what it cannot continue bit-identically, and leaves the folder as it was:
# no folder, a folder that is not a run folder, a run without a checkpoint, a completed run
# without a later time.end, a run stopped at time.max_steps without a larger one, --set of a field that would change the run, a time.end not after
# the checkpoint, a checkpoint of another scene, a truncated or damaged checkpoint, one
# written by another build, a run that broke, a diagnostics row duplicated or garbled, a frame
# cut short, and a staging folder that holds a finished output.
#   resume_refusals.sh FIPSPH SCENE WORKDIR
set -u
fipsph=$1 scene=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; cat out.txt 2>/dev/null; exit 1; }
# refused MESSAGE_REGEX ARGS...: exit code 1 and the message on stderr
refused() {
  expect=$1
  shift
  "$fipsph" "$@" > out.txt 2>&1
  rc=$?
  [ "$rc" = 1 ] || fail "fipsph $*: exit code $rc, expected 1"
  grep -Eq "$expect" out.txt || fail "fipsph $*: no message matching '$expect'"
  echo "ok: refused: fipsph $*"
}
"$fipsph" run "$scene" --set time.end=0.05 --out A --quiet > run.txt 2>&1 || fail "the run failed"
[ -f A/checkpoint.bin ] || fail "a completed run wrote no checkpoint"
before=$(cd A && find . -type f | sort | xargs md5sum)

refused "resume nowhere: no such folder" resume nowhere
mkdir plain && echo notes > plain/notes.txt
refused "resume plain: not a fipsph run folder" resume plain
"$fipsph" run "$scene" --set time.end=0.05 --set output.checkpoint_wall_seconds=0 --out N --quiet > run.txt 2>&1
rm N/checkpoint.bin
refused "resume N: the run wrote no checkpoint.bin" resume N
refused "resume A: the run completed at time.end = 0.05 s; continue it to a later end with --set time.end=T" resume A
refused "resume: --set fluids.0.density=900: only time.end, time.max_steps, .* may change" \
  resume A --set time.end=0.1 --set fluids.0.density=900
refused "resume A: time.end = 0.001 s, the checkpoint is at t = .* give a later one" resume A --set time.end=0.001
"$fipsph" run "$scene" --set time.end=1 --set time.max_steps=3 --out S --quiet > run.txt 2>&1 \
  || fail "the stopped run failed"
refused "resume S: time.max_steps = 3 and the checkpoint is at step 3: give a larger one" resume S
[ "$before" = "$(cd A && find . -type f | sort | xargs md5sum)" ] || fail "a refused resume changed A"

"$fipsph" run "$scene" --set time.end=0.05 --set fluids.0.density=999 --out B --quiet > run.txt 2>&1
cp A/checkpoint.bin B/checkpoint.bin
refused "resume B: checkpoint.bin holds another scene than .*manifest.yaml" resume B --set time.end=0.1

cp -r A C
head -c 2000 A/checkpoint.bin > C/checkpoint.bin
refused "checkpoint.bin: truncated or damaged checkpoint" resume C --set time.end=0.1
cp A/checkpoint.bin C/checkpoint.bin
python3 - C/checkpoint.bin <<'PY'
import sys
p = sys.argv[1]
d = bytearray(open(p, "rb").read())
d[len(d) // 2] ^= 0x01  # one bit inside the archive
open(p, "wb").write(bytes(d))
PY
refused "checkpoint.bin: damaged checkpoint \(checksum mismatch\)" resume C --set time.end=0.1
python3 - A/checkpoint.bin C/checkpoint.bin <<'PY'
import sys
d = open(sys.argv[1], "rb").read()
start = d.index(b"\nfipsph: ") + 9
end = d.index(b"\n", start)
d = d[:start] + b"0.0.1 (git 0000000)" + d[end:-8]
h = 1469598103934665603
for c in d:
    h = ((h ^ c) * 1099511628211) % (1 << 64)
open(sys.argv[2], "wb").write(d + h.to_bytes(8, "little"))
PY
refused "written by fipsph 0.0.1 \(git 0000000\), this is fipsph .*only in the build that wrote it" \
  resume C --set time.end=0.1

cp -r A D
sed -i 's/^status: "completed"/status: "broke"/' D/manifest.yaml
refused "resume D: the run broke .* would break again" resume D --set time.end=0.1

# what the continued run would carry forward is checked against the checkpoint
cp -r A G
sed -i 2p G/diagnostics.csv
refused "G/diagnostics.csv: line 3 is not the row of step 2 \(it begins '1'" resume G --set time.end=0.1
cp -r A G2
sed -i '2s/.*/garbage/' G2/diagnostics.csv
refused "G2/diagnostics.csv: line 2 is not the row of step 1 \(it begins 'garbage'" resume G2 --set time.end=0.1
"$fipsph" run "$scene" --set time.end=0.05 --set output.vtu=true --set output.every=0.01 --out F --quiet > run.txt 2>&1 \
  || fail "the run with frames failed"
frame=$(ls F/frames/*_000001.vtu)
head -c 1000 "$frame" > cut.vtu && mv cut.vtu "$frame"
refused "frame 1 of the checkpointed run has 1000 bytes, the checkpoint recorded [0-9]+" resume F --set time.end=0.1

# bounded: the header is read before the body, so neither a device nor a huge file is read whole
cp -r A Z
rm Z/checkpoint.bin && ln -s /dev/zero Z/checkpoint.bin
refused "Z/checkpoint.bin: not a regular file" resume Z --set time.end=0.1
rm Z/checkpoint.bin && truncate -s 20G Z/checkpoint.bin
refused "Z/checkpoint.bin: not a fipsph checkpoint" resume Z --set time.end=0.1
rm -f Z/checkpoint.bin

ls -d ./*.partial-* > /dev/null 2>&1 && fail "a refused resume left a staging folder"

cp -r A "E.partial-$$"
refused "resume E.partial-$$: this folder holds a finished output, not a run that was stopped" \
  resume "E.partial-$$" --set time.end=0.1
echo "ok: every refusal named its reason; A unchanged"
