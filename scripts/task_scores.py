#!/usr/bin/env python3
"""Write a run's per-(trial, task) scores to RUN_DIR/task_scores.csv.gz.

The scores the robust verdicts of scripts/claims.py test (docs/reproduction.md,
"Verdicts: the rule"): per curve (learning, warm_start) each task's mean
reward over the iterations (`auc`) and its last reward (`last`), per study
variant each task's reward (tadell_results/task_scores.py has the layout).
They come from curves.csv(.gz) and studies.csv(.gz), so a run whose curves
and studies are not committed (results/paper_trials30/) still has them; the
file is a few hundred kB where the curves are tens of MB. Deterministic: the
same CSVs give the same bytes.

  task_scores.py RUN_DIR [--out FILE]   (default RUN_DIR/task_scores.csv.gz)

Pure Python 3 standard library.
"""
import argparse
import os
import sys

from tadell_results import task_scores


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run")
    ap.add_argument("--out")
    args = ap.parse_args()
    if not os.path.isdir(args.run):
        print("task_scores.py: %s: no such directory" % args.run, file=sys.stderr)
        return 2
    if not any(os.path.exists(os.path.join(args.run, n)) for n in ("curves.csv", "curves.csv.gz")):
        print("task_scores.py: %s has no curves.csv(.gz)" % args.run, file=sys.stderr)
        return 2
    out = args.out or os.path.join(args.run, task_scores.FILE)
    n = task_scores.write(args.run, out)
    print("task_scores.py: wrote %s (%d scores)" % (out, n))
    return 0


if __name__ == "__main__":
    sys.exit(main())
