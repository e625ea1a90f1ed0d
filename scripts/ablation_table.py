#!/usr/bin/env python3
"""The ablation table of docs/reproduction.md, from the
sweeps scripts/ablation.sh writes: per domain and variant, TaDeLL's mean
learning reward (iterations 0..N, training tasks), its zero-shot reward on
the test tasks (mean ± s.e. over trials, median, interquartile mean), the
share of its zero-shot policies whose closed loop is unstable, and
Sinapov et al.'s zero-shot reward on the same tasks for comparison.
Every number is read from the points' summary.json; nothing is recomputed.

usage: ablation_table.py ABLATION_DIR   (default results/ablation)
"""
import json
import math
import os
import sys

DOMAINS = ["sm", "cartpole", "bicycle", "quadrotor"]


def fmt(x, digits=3):
    return "—" if x is None or (isinstance(x, float) and math.isnan(x)) else "%.*f" % (digits, x)


def main(argv):
    if len(argv) > 1 and argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0
    root = argv[1] if len(argv) > 1 else "results/ablation"
    if not os.path.isdir(root):
        print("ablation_table.py: no directory %s (run scripts/ablation.sh)" % root, file=sys.stderr)
        return 2
    print("| domain | variant | TaDeLL learning | TaDeLL zero-shot (mean ± s.e.) | median | IQM "
          "| unstable | Sinapov zero-shot |")
    print("|---|---|---|---|---|---|---|---|")
    for d in DOMAINS:
        plan_file = os.path.join(root, d, "sweep.json")
        if not os.path.exists(plan_file):
            continue
        plan = json.load(open(plan_file))
        for p in plan["points"]:
            summary = json.load(open(os.path.join(root, d, "points", p["label"], "summary.json")))
            curve = summary["phases"]["learning"]["tadell"]["curve"]["mean"]
            learning = sum(curve) / len(curve)
            z = summary["zero_shot"]["tadell"]
            r = z["reward"]
            s = summary["zero_shot"].get("sinapov", {}).get("reward", {})
            print("| %s | %s | %s | %s ± %s | %s | %s | %s | %s |" % (
                d, p["label"].split("=", 1)[1], fmt(learning), fmt(r.get("mean")), fmt(r.get("se")),
                fmt(r.get("median")), fmt(r.get("iqm")),
                "%.0f%%" % (100 * z["unstable_fraction"]) if z.get("unstable_fraction") is not None
                else "—", fmt(s.get("mean"))))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
