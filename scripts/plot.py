#!/usr/bin/env python3
"""Figures from a tadell results directory (reads only its CSV and JSON files).

  learning.png    Figure 1: learning curves of every method (mean over trials of the
                  per-trial task mean, with standard-error bands)
  warm_start.png  Figures 3b-d / 4: warm-start curves on the test tasks
  zero_shot.png   Figure 3a: zero-shot jumpstart per method (mean ± s.e. over trials)
  runtime.png     Figure 2: seconds per task against the number of tasks (log scale)

Each figure is drawn only when its data is there. The same colour marks a
method in every figure.

usage: plot.py RESULTS_DIR [--out DIR]
"""
import os
import sys


def _reexec_with_system_python():
    """numpy and matplotlib come from Debian (python3-numpy, python3-matplotlib),
    which /usr/bin/python3 sees; the python3 first on PATH may be another one."""
    if os.path.realpath(sys.executable) != os.path.realpath("/usr/bin/python3") and \
            os.path.exists("/usr/bin/python3") and not os.environ.get("TADELL_PLOT_REEXEC"):
        os.environ["TADELL_PLOT_REEXEC"] = "1"
        os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
    sys.exit("plot.py needs numpy and matplotlib: apt-get install python3-numpy python3-matplotlib")


try:
    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    _reexec_with_system_python()

import argparse
import csv
import json
from collections import defaultdict

COLOURS = {"pg": "#444444", "pg_ella": "#1f77b4", "tadell": "#d62728", "go_mtl": "#17becf",
           "tademtl": "#ff7f0e", "sinapov": "#2ca02c", "lqr": "#000000"}
LABELS = {"pg": "PG", "pg_ella": "PG-ELLA", "tadell": "TaDeLL", "go_mtl": "GO-MTL",
          "tademtl": "TaDeMTL", "sinapov": "Sinapov et al.", "lqr": "LQR (model-based)"}


def colour(m):
    return COLOURS.get(m, None)


def label(m):
    return LABELS.get(m, m)


def trial_means(rows):
    """(phase, method) -> array trials x iterations of the per-trial task mean."""
    acc = defaultdict(lambda: defaultdict(lambda: defaultdict(list)))
    for r in rows:
        acc[(r["phase"], r["method"])][int(r["trial"])][int(r["iteration"])].append(float(r["reward"]))
    out = {}
    for key, trials in acc.items():
        its = sorted({i for t in trials.values() for i in t})
        out[key] = np.array([[np.mean(trials[t][i]) for i in its] for t in sorted(trials)])
    return out


def mean_se(a):
    m = a.mean(axis=0)
    se = a.std(axis=0, ddof=1) / np.sqrt(a.shape[0]) if a.shape[0] > 1 else np.zeros_like(m)
    return m, se


def curves_figure(curves, phase, title, path, domain):
    keys = [k for k in curves if k[0] == phase]
    if not keys:
        return False
    fig, ax = plt.subplots(figsize=(6, 4))
    for _, method in keys:
        if method == "lqr":
            continue
        m, se = mean_se(curves[(phase, method)])
        x = np.arange(len(m))
        ax.plot(x, m, color=colour(method), label=label(method))
        ax.fill_between(x, m - se, m + se, color=colour(method), alpha=0.2, linewidth=0)
    if (phase, "lqr") in curves:
        ax.axhline(curves[(phase, "lqr")].mean(), color="black", linestyle="--", label=label("lqr"))
    ax.set_xlabel("policy-gradient iterations")
    ax.set_ylabel("average reward per step")
    ax.set_title("%s: %s" % (domain, title))
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return True


def zero_shot_figure(path_csv, path, domain):
    if not os.path.exists(path_csv):
        return False
    acc = defaultdict(lambda: defaultdict(list))
    for r in csv.DictReader(open(path_csv)):
        acc[r["method"]][int(r["trial"])].append(float(r["jumpstart"]))
    methods = [m for m in acc if m != "pg"]
    if not methods:
        return False
    fig, ax = plt.subplots(figsize=(5, 4))
    for i, m in enumerate(methods):
        per_trial = np.array([np.mean(v) for v in acc[m].values()])
        se = per_trial.std(ddof=1) / np.sqrt(len(per_trial)) if len(per_trial) > 1 else 0
        ax.bar(i, per_trial.mean(), yerr=se, color=colour(m), capsize=4)
    ax.set_xticks(range(len(methods)))
    ax.set_xticklabels([label(m) for m in methods])
    ax.axhline(0, color="black", linewidth=0.8)
    ax.set_ylabel("zero-shot jumpstart over theta_init")
    ax.set_title("%s: zero-shot transfer" % domain)
    ax.grid(alpha=0.3, axis="y")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return True


def runtime_figure(path_csv, path, domain):
    if not os.path.exists(path_csv):
        return False
    acc = defaultdict(lambda: defaultdict(list))
    for r in csv.DictReader(open(path_csv)):
        acc[r["method"]][int(r["n_tasks"])].append(float(r["seconds_per_task"]))
    fig, ax = plt.subplots(figsize=(5, 4))
    for m, by_n in acc.items():
        ns = sorted(by_n)
        mean = np.array([np.mean(by_n[n]) for n in ns])
        se = np.array([np.std(by_n[n], ddof=1) / np.sqrt(len(by_n[n])) if len(by_n[n]) > 1 else 0
                       for n in ns])
        ax.errorbar(ns, mean, yerr=se, color=colour(m), label=label(m), marker="o", capsize=3)
    ax.set_yscale("log")
    ax.set_xlabel("number of tasks")
    ax.set_ylabel("wall time per task (s, one thread)")
    ax.set_title("%s: runtime" % domain)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return True


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("results_dir")
    ap.add_argument("--out", help="output directory (default: RESULTS_DIR/plots)")
    args = ap.parse_args()
    d = args.results_dir
    out = args.out or os.path.join(d, "plots")
    os.makedirs(out, exist_ok=True)
    domain = json.load(open(os.path.join(d, "summary.json"))).get("domain", "")
    curves = trial_means(csv.DictReader(open(os.path.join(d, "curves.csv"))))
    made = []
    if curves_figure(curves, "learning", "learning curves (training tasks)", os.path.join(out, "learning.png"), domain):
        made.append("learning.png")
    if curves_figure(curves, "warm_start", "warm starts (test tasks)", os.path.join(out, "warm_start.png"), domain):
        made.append("warm_start.png")
    if zero_shot_figure(os.path.join(d, "zero_shot.csv"), os.path.join(out, "zero_shot.png"), domain):
        made.append("zero_shot.png")
    if runtime_figure(os.path.join(d, "runtime.csv"), os.path.join(out, "runtime.png"), domain):
        made.append("runtime.png")
    print("wrote %s in %s" % (", ".join(made) if made else "nothing", out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
