#!/usr/bin/env python3
"""SIGKILL a run at unit boundaries and at random moments inside units,
resume it, and compare with an uninterrupted run.

A unit is complete only once its file has been renamed into place, so a
killed run may leave temporary files but never a unit that looks complete
and is not; `--resume` must then give exactly the files of a run that was
never killed. The random moments are drawn from a seeded generator (the
seed is printed), so a failure can be replayed.

usage: kill_resume.py TADELL_BINARY SOURCE_DIR [--seed S] [--kills N]
"""
import argparse
import filecmp
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time

OVERRIDES = ["trials=5", "tasks.train=5", "evaluation.iterations=8", "warm_start.iterations=8"]


def run_args(binary, config, out, extra=()):
    return [binary, "run", config] + OVERRIDES + ["--out", out, "--threads", "2"] + list(extra)


def result_files(d):
    """Relative paths of the result files (not meta.json, units/ or shards/)."""
    out = []
    for root, _, files in os.walk(d):
        rel_root = os.path.relpath(root, d)
        if rel_root.split(os.sep)[0] in ("units", "shards"):
            continue
        for f in files:
            rel = os.path.normpath(os.path.join(rel_root, f))
            if rel != "meta.json":
                out.append(rel)
    return sorted(out)


def strip_seconds(path):
    with open(path) as f:
        return [",".join(line.rstrip("\n").split(",")[:3]) for line in f]


def same(a, b):
    fa, fb = result_files(a), result_files(b)
    if fa != fb:
        return "different files: %s vs %s" % (fa, fb)
    for f in fa:
        if f == "runtime.csv":
            if strip_seconds(os.path.join(a, f)) != strip_seconds(os.path.join(b, f)):
                return f + " differs"
        elif not filecmp.cmp(os.path.join(a, f), os.path.join(b, f), shallow=False):
            return f + " differs"
    return None


def units_done(d):
    try:
        return sorted(f for f in os.listdir(os.path.join(d, "units")) if f.endswith(".json"))
    except FileNotFoundError:
        return []


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("binary")
    ap.add_argument("source")
    ap.add_argument("--seed", type=int, default=int(time.time()) % 100000)
    ap.add_argument("--kills", type=int, default=2)
    args = ap.parse_args()
    rng = random.Random(args.seed)
    print("seed %d" % args.seed, flush=True)
    config = os.path.join(args.source, "configs", "smoke.yaml")
    tmp = tempfile.mkdtemp(prefix="tadell-kill-")
    try:
        plain = os.path.join(tmp, "plain")
        t0 = time.monotonic()
        subprocess.run(run_args(args.binary, config, plain), check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        duration = time.monotonic() - t0
        print("uninterrupted run: %.2f s" % duration, flush=True)

        cases = [("boundary", k) for k in (1, 3)]
        cases += [("random", rng.uniform(0.05, 0.95) * duration) for _ in range(args.kills)]
        failures = 0
        for i, (kind, when) in enumerate(cases):
            out = os.path.join(tmp, "run%d" % i)
            p = subprocess.Popen(run_args(args.binary, config, out),
                                 stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            if kind == "boundary":
                # Kill as soon as the k-th unit file is in place.
                deadline = time.monotonic() + 120
                while len(units_done(out)) < when and p.poll() is None and time.monotonic() < deadline:
                    time.sleep(0.0005)
            else:
                time.sleep(when)
            p.send_signal(signal.SIGKILL)
            p.wait()
            done = units_done(out)
            leftovers = [f for f in os.listdir(os.path.join(out, "units"))] if os.path.isdir(
                os.path.join(out, "units")) else []
            r = subprocess.run([args.binary, "run", config] + OVERRIDES + ["--resume", out, "--threads", "2"],
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            diff = same(plain, out) if r.returncode == 0 else "resume failed: " + r.stderr
            label = "%s %s" % (kind, ("after unit %d" % when) if kind == "boundary" else "at %.2f s" % when)
            print("%-24s killed with %d units complete (%d files in units/): %s" %
                  (label, len(done), len(leftovers), diff or "resumed run identical"), flush=True)
            failures += diff is not None
        if failures:
            print("FAILED: %d of %d killed runs did not resume to the same files (seed %d)" %
                  (failures, len(cases), args.seed))
            return 1
        print("all %d killed runs resumed to byte-identical files" % len(cases))
        return 0
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
