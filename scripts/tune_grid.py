#!/usr/bin/env python3
"""Grid search of the dictionary learners' k, mu, lambda on the tuning tasks.

Runs `tadell run CONFIG tuning=true` (the protocol on the tuning tasks only:
first half as training tasks, second half as test tasks; the test tasks are
never touched) for every point of the grid, applying each value to both
PG-ELLA and TaDeLL (pg_ella.X=v tadell.X=v), and scores each point by the
combined performance of the methods, as the paper did:

    score = mean( mean learning curve of pg_ella, mean learning curve of tadell,
                  zero-shot reward of tadell, mean warm-start curve of tadell )

(per-step rewards, averaged over trials). Prints a table sorted by score and
writes it as CSV with --csv.

usage: tune_grid.py CONFIG --grid k=1,2,3 --grid mu=0.1,1,10 --grid lambda=1e-3,1e-1
                    [--binary build/tadell] [--csv out.csv] [--work DIR] [extra overrides...]
"""
import argparse
import csv
import itertools
import json
import os
import subprocess
import sys
import tempfile


def mean(v):
    return sum(v) / len(v)


def score(summary):
    ph = summary["phases"]
    parts = {
        "pg_ella_learning": mean(ph["learning"]["pg_ella"]["curve"]["mean"]),
        "tadell_learning": mean(ph["learning"]["tadell"]["curve"]["mean"]),
        "tadell_zero_shot": summary["zero_shot"]["tadell"]["reward"]["mean"],
        "tadell_warm_start": mean(ph["warm_start"]["tadell"]["curve"]["mean"]),
    }
    return mean(list(parts.values())), parts


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("config")
    ap.add_argument("overrides", nargs="*", help="extra key.path=value overrides for every run")
    ap.add_argument("--grid", action="append", required=True, help="name=v1,v2,... (k, mu, lambda)")
    ap.add_argument("--binary", default=os.path.join(os.path.dirname(__file__), "..", "build", "tadell"))
    ap.add_argument("--csv")
    ap.add_argument("--work", help="directory for the runs (default: a temporary one)")
    args = ap.parse_args()
    names, values = [], []
    for g in args.grid:
        name, _, vals = g.partition("=")
        names.append(name)
        values.append(vals.split(","))
    work = args.work or tempfile.mkdtemp(prefix="tadell-tune-")
    rows = []
    for point in itertools.product(*values):
        label = "_".join("%s%s" % (n, v) for n, v in zip(names, point))
        out = os.path.join(work, label)
        cmd = [args.binary, "run", args.config, "tuning=true",
               "methods=[pg,pg_ella,tadell]", "experiments=[learning,zero_shot,warm_start]"]
        cmd += ["%s.%s=%s" % (m, n, v) for n, v in zip(names, point) for m in ("pg_ella", "tadell")]
        cmd += args.overrides + ["--out", out]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        s, parts = score(json.load(open(os.path.join(out, "summary.json"))))
        row = dict(zip(names, point), score=s, **parts)
        rows.append(row)
        print("%-40s score %.4f  %s" % (label, s, "  ".join("%s %.3f" % kv for kv in parts.items())),
              flush=True)
    rows.sort(key=lambda r: -r["score"])
    print("\nbest: " + ", ".join("%s=%s" % (n, rows[0][n]) for n in names) + "  score %.4f" % rows[0]["score"])
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            w.writeheader()
            w.writerows(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
