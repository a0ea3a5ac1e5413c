#!/bin/sh
# The output folder's guarantees at the command line (docs/output.md, "publishing" and "one
# writer"): a refused publish keeps the new output where its message says; a symbolic link to
# a folder that does not exist yet receives the output; a process killed in the publish leaves
# nothing that `resume` would continue over the new result; a user's file in frames/ survives a
# re-run; a second writer is refused naming the first; a folder left by a killed run is found
# from its final name; the commands printed for the user are shell-quoted; a run that fails
# keeps what it wrote and says where.
#   output_folder_cases.sh FIPSPH SCENE WORKDIR
set -u
fipsph=$1 scene=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; cat out.txt 2>/dev/null; exit 1; }
ok() { echo "ok: $*"; }
# wait_for DIR GLOB: until a path in DIR matching GLOB exists (60 s at most)
wait_for() {
  i=0
  until (cd "$1" && ls -d $2) > /dev/null 2>&1; do
    i=$((i + 1))
    [ $i -le 600 ] || fail "nothing matching $1/$2 appeared within 60 s"
    sleep 0.1
  done
}
long="--set time.end=1e5 --set output.vtu=true --set output.every=0.001 --quiet"

# 1. A file appears in the (empty) output folder during the run: the publish is refused, the
# new output is kept, complete, in the folder the message names.
mkdir e
"$fipsph" run "$scene" $long --out e > out.txt 2>&1 &
pid=$!
wait_for . "e.partial-*/frames/*_000001.vtu"
echo n > e/notes.txt
kill -s INT $pid
wait $pid
kept=$(sed -n "s/.*is kept, complete, in '\([^']*\)'.*/\1/p" out.txt)
[ -n "$kept" ] || fail "the refusal names no folder"
[ -f "$kept/manifest.yaml" ] && [ -f "$kept/diagnostics.csv" ] || fail "the folder the message names ($kept) has no output"
[ "$(cat e/notes.txt)" = n ] && [ "$(ls e)" = notes.txt ] || fail "the user's folder e changed"
"$fipsph" resume "$kept" > out.txt 2>&1 && fail "resume continued a kept output"
grep -q "holds a finished output" out.txt || fail "resume of a kept output: no reason"
ok "a refused publish keeps the output where it says"

# 2. A dangling symbolic link as --out: its target receives the output.
ln -s later/target dangle
"$fipsph" run "$scene" --out dangle --quiet > out.txt 2>&1 || fail "a run into a dangling link failed"
[ -f later/target/manifest.yaml ] && [ -L dangle ] || fail "the link's target has no output"
ok "a dangling link names its target"

# 3. Killed just after the swap into a folder that held an interrupted run: the new result is in
# place and the previous output, left beside it, is refused by resume.
"$fipsph" run "$scene" --set time.end=1 --set time.max_steps=3 --out k --quiet > out.txt 2>&1
FIPSPH_TEST_PUBLISH_STOP=3 "$fipsph" run "$scene" --set time.end=0.02 --out k --quiet > out.txt 2>&1
[ $? = 137 ] || fail "the publish hook did not kill the run"
grep -q '^status: "completed"' k/manifest.yaml || fail "the new result is not in place"
left=$(ls -d k.partial-* 2>/dev/null | head -n 1)
[ -n "$left" ] && grep -q '^status: "stopped"' "$left/manifest.yaml" || fail "the previous output is not beside it"
"$fipsph" resume "$left" --set time.max_steps=100 > out.txt 2>&1 && fail "resume continued the replaced output"
grep -q "holds a finished output" out.txt || fail "resume of a replaced output: no reason"
grep -q '^status: "completed"' k/manifest.yaml || fail "a refused resume changed k"
ok "a kill in the publish loses nothing and resume refuses the old output"

# 4. A user's file in frames/ survives a re-run.
"$fipsph" run "$scene" --set output.vtu=true --out f --quiet > out.txt 2>&1 || fail "run f"
echo mine > f/frames/picked.txt
"$fipsph" run "$scene" --set output.vtu=true --out f --quiet > out.txt 2>&1 || fail "re-run f"
[ "$(cat f/frames/picked.txt)" = mine ] || fail "the user's file in frames/ was lost"
ok "a user's file in frames/ survives a re-run"

# 5. A second writer is refused with the first one's pid; a resume of the live staging folder too.
"$fipsph" run "$scene" $long --out w > first.txt 2>&1 &
pid=$!
wait_for . "w.partial-*/diagnostics.csv"
"$fipsph" run "$scene" --out w --quiet > out.txt 2>&1 && fail "a second writer ran"
grep -q "is being written by process $pid on host" out.txt || fail "the refusal does not name process $pid"
staging=$(ls -d w.partial-* | head -n 1)
"$fipsph" resume "$staging" > out.txt 2>&1 && fail "a resume of a live staging folder ran"
grep -q "is being written by process $pid" out.txt || fail "the resume refusal does not name process $pid"
kill -s INT $pid
wait $pid
grep -q '^status: "interrupted"' w/manifest.yaml || fail "the first writer's output is not in place"
ok "a second writer is refused naming the first"

# 6. A killed run's folder is found from the final name, and its pid need not be dead: the lock
# decides (a pid reused after a reboot does not block it). The printed command is quoted.
mkdir "s p"
"$fipsph" run "$scene" $long --set output.checkpoint_every=0.01 --out "s p/r" > out.txt 2>&1 &
pid=$!
wait_for "s p" "r.partial-*/checkpoint.bin"
kill -9 $pid
wait $pid
mv "s p/r.partial-$pid" "s p/r.partial-1"
"$fipsph" resume "s p/r" > out.txt 2>&1 && fail "resume of a missing folder ran"
grep -q "continue it with: fipsph resume 's p/r.partial-1'" out.txt || fail "resume does not point at the staging folder"
"$fipsph" resume "s p/r.partial-1" > out.txt 2>&1 &
pid=$!
wait_for "s p" "r.partial-$pid"
sleep 0.5
kill -s INT $pid
wait $pid
[ $? = 130 ] || fail "the resume of a staging folder named after pid 1 failed"
grep -q '^status: "interrupted"' "s p/r/manifest.yaml" || fail "the resumed run is not in place"
[ -e "s p/r.partial-1" ] && fail "the continued staging folder is still there"
grep -q "continue with: fipsph resume '[^']*/s p/r'$" out.txt || fail "the continue command is not quoted"
ok "a killed run is found from its name; commands are quoted"

# 6b. A killed run is not continued over a result published after it started.
"$fipsph" run "$scene" $long --set output.checkpoint_every=0.01 --out n > out.txt 2>&1 &
pid=$!
wait_for . "n.partial-$pid/checkpoint.bin"
kill -9 $pid
wait $pid
sleep 1.1
"$fipsph" run "$scene" --out n --quiet > out.txt 2>&1 || fail "the newer run into n failed"
newer=$(md5sum n/manifest.yaml)
"$fipsph" resume "n.partial-$pid" > out.txt 2>&1 && fail "a killed run was continued over a newer result"
grep -q "holds a run started at .* after this one" out.txt || fail "the refusal does not say why"
[ "$newer" = "$(md5sum n/manifest.yaml)" ] || fail "the refused resume changed n"
ok "a killed run is not continued over a newer result"
# 7. A run that fails mid-way (here: a folder where its next checkpoint goes, as a full disk or
# a vanished mount would fail a write) leaves the folder as it was, keeps what it wrote and says
# where, with the command that continues it.
"$fipsph" run "$scene" --set time.end=0.02 --out x --quiet > out.txt 2>&1 || fail "run x"
before=$(md5sum x/manifest.yaml)
"$fipsph" run "$scene" $long --set output.checkpoint_every=0.01 --out x > out.txt 2>&1 &
pid=$!
wait_for . "x.partial-$pid/checkpoint.bin"
until mkdir "x.partial-$pid/checkpoint.bin.tmp" 2> /dev/null; do sleep 0.01; done  # the next checkpoint cannot be written
( sleep 30; kill -9 $pid ) > /dev/null 2>&1 &
watchdog=$!
wait $pid
rc=$?
kill $watchdog 2> /dev/null
[ $rc = 1 ] || fail "the failing run did not exit 1 (exit $rc)"
grep -q "is as it was before this run; what this one wrote is kept in [^ ]*x.partial-$pid: once the cause is fixed, continue it with: fipsph resume" out.txt \
  || fail "the failure does not say where the results are"
[ "$before" = "$(md5sum x/manifest.yaml)" ] || fail "the failing run changed x"
[ -f "x.partial-$pid/checkpoint.bin" ] && [ -f "x.partial-$pid/diagnostics.csv" ] || fail "the failing run's output was not kept"
ok "a run that fails keeps its output and says where"
echo "ok: every output-folder case kept the results"
