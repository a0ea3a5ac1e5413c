#!/usr/bin/env python3
"""Fuzz test of the output folder's state machine (docs/output.md, "publishing", "one writer").

Random sequences of what users do to two output folders: a short run, a long run stopped by
SIGINT or killed with SIGKILL at a random moment (during set-up, the loop or the publish), a
resume of a folder or of what a killed run left, a second writer while one runs, files of the
user's put beside a run's files and among its frames. After every operation it asserts:

  - no completed result is lost: each folder holds the output of the last command that
    published there (its manifest, byte for byte), or, when a command was killed, that one or a
    whole new output of the killed command;
  - every file the user put anywhere is still there, or (after a kill in the publish) in one
    leftover folder next to it, with its content;
  - every leftover `*.partial-*` folder is either a stopped run that `resume` continues or a
    finished output that `resume` refuses, never a half-written folder that a resume would
    continue over a newer result.

usage: output_folder_fuzz.py FIPSPH SCENE WORKDIR [--seed N] [--ops N]
"""
import argparse
import hashlib
import os
import random
import shutil
import signal
import subprocess
import sys
import time


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


class Fuzz:
    def __init__(self, fipsph, scene, work, rng):
        self.fipsph, self.scene, self.work, self.rng = fipsph, scene, work, rng
        self.folders = ["a", "b"]
        self.published = {}  # folder -> manifest digest it must hold
        self.history = set()  # every manifest digest ever published
        self.user_files = {}  # relative path -> content
        self.log = []

    def path(self, *p):
        return os.path.join(self.work, *p)

    def cmd(self, args, wait=True):
        full = [self.fipsph] + args
        self.log.append(" ".join(args))
        if wait:
            return subprocess.run(full, cwd=self.work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=120)
        return subprocess.Popen(full, cwd=self.work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)

    def manifest(self, folder):
        m = self.path(folder, "manifest.yaml")
        return digest(m) if os.path.isfile(m) else None

    def fail(self, why):
        print("FAIL:", why)
        print("operations:")
        for line in self.log:
            print("  ", line)
        for root, dirs, files in os.walk(self.work):
            for f in files:
                print("   ", os.path.relpath(os.path.join(root, f), self.work))
        sys.exit(1)

    def after_publish(self, folder, rc, out):
        """A command that ended by itself: rc 0 / 3 / 128+N published (128+N before its staging
        folder existed: nothing); 1 or 2 changed nothing; a signal that came before the handlers
        were installed (rc < 0) ended it as a kill does."""
        if rc < 0:
            self.killed(folder)
        elif rc >= 128 and "no run output was being written" in out:
            return  # a signal before the run's staging folder existed: nothing was published
        elif rc in (0, 3) or rc >= 128:
            self.published[folder] = self.manifest(folder)
            self.history.add(self.published[folder])
            if self.published[folder] is None:
                self.fail(f"{folder}: exit {rc} but no manifest: {out}")
        elif rc not in (1, 2):
            self.fail(f"{folder}: unexpected exit code {rc}: {out}")

    # --- operations
    def short_run(self, folder):
        r = self.cmd(["run", self.scene, "--set", "output.vtu=true", "--set", "time.end=0.05", "--out", folder, "--quiet"])
        self.after_publish(folder, r.returncode, r.stdout.decode(errors="replace"))

    def long_run(self, folder, how, extra=()):
        p = self.cmd(["run", self.scene, "--set", "output.vtu=true", "--set", "output.every=0.01", "--set",
                      "time.end=1e4", "--set", "output.checkpoint_every=0.02", *extra, "--out", folder, "--quiet"],
                     wait=False)
        time.sleep(self.rng.uniform(0.0, 1.5))
        if how == "kill":
            p.send_signal(signal.SIGKILL)
            p.wait()
            self.killed(folder)
        else:
            p.send_signal(signal.SIGINT)
            out = p.communicate()[0].decode(errors="replace")
            self.after_publish(folder, p.returncode, out)

    def killed(self, folder):
        """After a SIGKILL the folder holds what it held, or a whole new output."""
        now = self.manifest(folder)
        if now != self.published.get(folder):
            status = open(self.path(folder, "manifest.yaml")).read()
            if 'status: "running"' in status:
                self.fail(f"{folder}: a killed command left a running manifest in place")
            self.published[folder] = now
            self.history.add(now)

    def resume(self, folder):
        targets = [folder] + sorted(e for e in os.listdir(self.work) if e.startswith(folder + ".partial-"))
        target = self.rng.choice(targets)
        if target != folder or self.rng.random() < 0.5:
            p = self.cmd(["resume", target, "--set", "time.end=1e4", "--quiet"] if target == folder else
                         ["resume", target, "--quiet"], wait=False)
            time.sleep(self.rng.uniform(0.2, 1.0))
            p.send_signal(signal.SIGINT)
            out = p.communicate()[0].decode(errors="replace")
            rc = p.returncode
        else:
            r = self.cmd(["resume", target, "--set", "time.max_steps=1000000000", "--set", "time.end=0.5", "--quiet"])
            out, rc = r.stdout.decode(errors="replace"), r.returncode
        if rc == 1 and target != folder and "holds a finished output" in out:
            return  # a leftover a publish swapped out: refused, as it must be
        self.after_publish(folder, rc, out)

    def second_writer(self, folder):
        p = self.cmd(["run", self.scene, "--set", "time.end=1e4", "--out", folder, "--quiet"], wait=False)
        deadline = time.time() + 30
        while not os.path.isdir(self.path(f"{folder}.partial-{p.pid}")):
            if time.time() > deadline or p.poll() is not None:
                break
            time.sleep(0.05)
        r = self.cmd(["run", self.scene, "--out", folder, "--quiet"])
        out = r.stdout.decode(errors="replace")
        if r.returncode != 1 or "is being written by process" not in out:
            self.fail(f"{folder}: a second writer was not refused (exit {r.returncode}): {out}")
        p.send_signal(signal.SIGINT)
        out = p.communicate()[0].decode(errors="replace")
        self.after_publish(folder, p.returncode, out)

    def user_file(self, folder):
        where = self.rng.choice(["", "frames"])
        d = self.path(folder, where)
        if not os.path.isdir(self.path(folder)) or not os.path.isdir(d):
            return
        name = os.path.join(folder, where, f"user_{len(self.user_files)}.txt")
        content = f"user file {len(self.user_files)}"
        with open(self.path(name), "w") as f:
            f.write(content)
        self.user_files[name] = content
        self.log.append(f"(user file {name})")

    # --- invariants
    def check(self):
        for folder, want in self.published.items():
            if self.manifest(folder) != want:
                self.fail(f"{folder}: its published result was lost or replaced by a command that did not publish")
        for rel, content in self.user_files.items():
            folder, rest = rel.split(os.sep, 1)
            places = [rel] + [os.path.join(e, rest) for e in os.listdir(self.work)
                              if e.startswith(folder + ".partial-") or e.startswith(folder + ".old-")]
            found = [p for p in places if os.path.isfile(self.path(p)) and open(self.path(p)).read() == content]
            if len(found) != 1:
                self.fail(f"the user's file {rel} is in {len(found)} places")
            if found[0] != rel:  # in a leftover: the user moves it back, as the message says
                os.makedirs(os.path.dirname(self.path(rel)), exist_ok=True)
                os.replace(self.path(found[0]), self.path(rel))
                self.log.append(f"(user moves {found[0]} back to {rel})")
        for e in os.listdir(self.work):
            if ".partial-" not in e:
                continue
            m = self.path(e, "manifest.yaml")
            if os.path.isfile(m) and digest(m) in self.history and not os.path.isfile(self.path(e, ".fipsph-outputs")):
                self.fail(f"{e}: an output that was published once lies in a folder resume would continue")

    def run(self, ops):
        actions = [
            (3, lambda f: self.short_run(f)),
            (3, lambda f: self.long_run(f, "int")),
            (3, lambda f: self.long_run(f, "kill")),
            (3, lambda f: self.resume(f)),
            (1, lambda f: self.second_writer(f)),
            (3, lambda f: self.user_file(f)),
        ]
        weights = [w for w, _ in actions]
        for _ in range(ops):
            folder = self.rng.choice(self.folders)
            action = self.rng.choices([a for _, a in actions], weights)[0]
            action(folder)
            self.check()
        print(f"ok: {ops} operations, {len(self.user_files)} user files, every result and file kept")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("fipsph")
    ap.add_argument("scene")
    ap.add_argument("work")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--ops", type=int, default=40)
    a = ap.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    Fuzz(os.path.abspath(a.fipsph), os.path.abspath(a.scene), a.work, random.Random(a.seed)).run(a.ops)


if __name__ == "__main__":
    main()
