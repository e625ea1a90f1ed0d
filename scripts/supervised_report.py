#!/usr/bin/env python3
"""The tables, claims and figures of the supervised runs (docs/supervised.md).

Reads the summary.json of a run directory RESULTS, or of every run under
RESULTS (default
results/supervised/: school, landmine, synthetic_regression,
synthetic_classification, landmine_ella) and of the noise sweeps
(synthetic_noise_descriptor/, synthetic_noise_all/, their points'
summary.json), and writes
  RESULTS/tables.md      per data set the learning and zero-shot scores of
                         every method (mean ± s.e. over trials, every
                         metric), the claims with their verdicts, and the
                         recovery of the true models against the noise;
  RESULTS/plots/*.png    sample efficiency, zero-shot against training
                         tasks seen, recovery against noise (with --plots).
Nothing is recomputed: every number is a summary.json's.

Verdicts: the rule of docs/reproduction.md, "Verdicts: the rule"
(tadell_results/verdicts.py, shared with scripts/claims.py). A claim "a
beats b" gets the sign-flip test of the primary metric's per-trial means
(summary.json) and the same test of its per-trial IQMs over tasks (from
supervised.csv); each is "holds" (a better, p < 0.05), "does not hold" (b
better, p < 0.05) or "not shown"; the verdict is their common outcome, else
"mixed: mean X, robust Y". "a is close to b" holds when |difference| < 0.02
and p >= 0.05, does not hold when |difference| >= 0.02 and p < 0.05, else
is not shown, on each test. For RMSE (lower is better) the differences are
b - a. P(a > b) with its interval is summary.json's.

usage: supervised_report.py [RESULTS] [--plots] [--check]
  --check: exit non-zero when tables.md differs from what the summaries give
"""
import argparse
import json
import os
import sys

from tadell_results import supervised_claims

RUNS = ["school", "landmine", "synthetic_regression", "synthetic_classification"]
SWEEPS = {"synthetic_noise_descriptor": "descriptor noise (std of the noise on phi)",
          "synthetic_noise_all": "noise (target and descriptor noise std, together)"}
CLAIMS = [
    ("learning", "auc", "tadell", "ella", "beats",
     "descriptors help lifelong learning: TaDeLL's models of the training tasks beat ELLA's"),
    ("zero_shot", "reward", "tadell", "pooled", "beats",
     "TaDeLL's zero-shot models beat the pooled model"),
    ("zero_shot", "reward", "tadell", "nearest", "beats",
     "TaDeLL's zero-shot models beat the nearest-descriptor task's model"),
    ("zero_shot", "reward", "tadell", "mean", "beats",
     "TaDeLL's zero-shot models beat the mean of the training tasks' models"),
    ("zero_shot", "reward", "tadell", "descriptor_ridge", "beats",
     "TaDeLL's zero-shot models beat a direct regression from descriptors"),
    ("learning", "auc", "tadell", "tademtl", "close",
     "TaDeLL is close to TaDeMTL on the training tasks"),
    ("zero_shot", "reward", "tadell", "tademtl", "close",
     "TaDeLL is close to TaDeMTL on zero-shot"),
]


def cell(c):
    if not c or c.get("mean") is None:
        return "–"
    se = c.get("se")
    return "%.4f ± %.4f" % (c["mean"], se) if se is not None else "%.4f" % c["mean"]


def method_table(s):
    metrics = list(s["metrics"])
    methods = s.get("methods") or sorted(set(s["phases"].get("learning", {})) | set(s["zero_shot"]))
    head = ["method"] + ["learning %s" % m for m in metrics] + ["zero-shot %s" % m for m in metrics]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for m in methods:
        row = [m]
        for metric in metrics:
            row.append(cell(s["metrics"][metric]["phases"].get("learning", {}).get(m, {}).get("auc")))
        for metric in metrics:
            row.append(cell(s["metrics"][metric]["zero_shot"].get(m, {}).get("reward")))
        lines.append("| " + " | ".join(row) + " |")
    return lines


def claims_table(results, runs):
    names = [n for n in ordered(runs) if n != "landmine_ella"]
    lines = ["| claim | " + " | ".join(names) + " |", "|---|" + "---|" * len(names)]
    sruns = {n: supervised_claims.run_for(results, n, runs[n]) for n in names}
    for phase, stat, a, b, kind, text in CLAIMS:
        row = [text]
        for n in names:
            c = supervised_claims.claim(sruns[n], phase, stat, a, b, kind)
            row.append("–" if c is None else c)
        lines.append("| " + " | ".join(row) + " |")
    return lines


def sweep_points(results, sweep):
    d = os.path.join(results, sweep)
    if not os.path.exists(os.path.join(d, "sweep.json")):
        return []
    plan = json.load(open(os.path.join(d, "sweep.json")))
    points = []
    for p in plan["points"]:
        path = os.path.join(d, "points", p["label"], "summary.json")
        if os.path.exists(path):
            # The swept value: the last override's (every key of the axis takes it).
            points.append((float(p["overrides"][-1].split("=", 1)[1]), json.load(open(path))))
    return sorted(points, key=lambda x: x[0])


def recovery_table(results, sweep, title):
    points = sweep_points(results, sweep)
    if not points:
        return []
    methods = [m for m in ["single_task", "ella", "tadell", "go_mtl", "tademtl", "descriptor_ridge",
                           "nearest", "pooled", "mean"]]
    lines = ["Relative error ||theta - theta*|| / ||theta*|| against the %s:" % title, "",
             "| %s | " % sweep.replace("synthetic_noise_", "noise: ") +
             " | ".join("%s learning" % m for m in methods[:5]) + " | " +
             " | ".join("%s zero-shot" % m for m in ["tadell", "tademtl", "descriptor_ridge",
                                                     "nearest", "mean"]) + " |",
             "|" + "---|" * 11]
    for value, s in points:
        e = s["metrics"]["theta_error"]
        row = ["%g" % value]
        for m in methods[:5]:
            row.append(cell(e["phases"].get("learning", {}).get(m, {}).get("auc")))
        for m in ["tadell", "tademtl", "descriptor_ridge", "nearest", "mean"]:
            row.append(cell(e["zero_shot"].get(m, {}).get("reward")))
        lines.append("| " + " | ".join(row) + " |")
    return lines


def ordered(runs):
    known = [n for n in RUNS + ["landmine_ella"] if n in runs]
    return known + sorted(n for n in runs if n not in known)


def tables(results, runs):
    out = ["<!-- written by scripts/supervised_report.py from the summary.json files -->", ""]
    for n in ordered(runs):
        s = runs[n]
        out += ["### %s (%s, %d trials, primary metric %s)" % (n, s["problem"], s["trials"],
                                                               s["primary_metric"]), ""]
        out += method_table(s) + [""]
    out += ["### Claims", ""] + claims_table(results, runs) + [""]
    for sweep, title in SWEEPS.items():
        t = recovery_table(results, sweep, title)
        if t:
            out += ["### Recovery: %s" % sweep, ""] + t + [""]
    return "\n".join(out)


def plots(results, runs):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(os.path.join(results, "plots"), exist_ok=True)
    names = [n for n in ordered(runs) if n != "landmine_ella"]
    for phase, title in (("sample_efficiency", "learning vs training samples per task"),
                         ("sample_efficiency_zero_shot", "zero-shot vs training samples per task"),
                         ("tasks_seen", "zero-shot vs training tasks seen")):
        fig, axes = plt.subplots(1, len(names), figsize=(4.2 * len(names), 3.4), squeeze=False)
        for ax, n in zip(axes[0], names):
            s = runs[n]
            x = s.get("steps", {}).get(phase, [])
            for m, entry in s["phases"].get(phase, {}).items():
                mean = [v if v is not None else float("nan") for v in entry["curve"]["mean"]]
                if len(mean) == len(x):
                    ax.plot(x, mean, marker="o", label=m)
            ax.set_title(n, fontsize=9)
            ax.set_xscale("log")
            ax.set_xlabel("tasks seen" if phase == "tasks_seen" else "samples per task n")
            ax.set_ylabel(s["primary_metric"])
        axes[0][-1].legend(fontsize=7)
        fig.suptitle(title)
        fig.tight_layout()
        fig.savefig(os.path.join(results, "plots", phase + ".png"), dpi=110)
        plt.close(fig)
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.4))
    for ax, (sweep, title) in zip(axes, SWEEPS.items()):
        points = sweep_points(results, sweep)
        if not points:
            continue
        x = [max(v, 1e-3) for v, _ in points]
        for m, part in (("single_task", "learning"), ("ella", "learning"), ("tadell", "learning"),
                        ("tadell", "zero_shot"), ("tademtl", "zero_shot"),
                        ("descriptor_ridge", "zero_shot"), ("nearest", "zero_shot")):
            y = []
            for _, s in points:
                e = s["metrics"]["theta_error"]
                c = (e["phases"].get("learning", {}).get(m, {}).get("auc") if part == "learning"
                     else e["zero_shot"].get(m, {}).get("reward"))
                y.append(c["mean"] if c and c.get("mean") is not None else float("nan"))
            ax.plot(x, y, marker="o", label="%s (%s)" % (m, part.replace("_", "-")))
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(title + " (0 drawn at 1e-3)")
        ax.set_ylabel("||theta - theta*|| / ||theta*||")
    axes[1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(results, "plots", "recovery.png"), dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("results", nargs="?", default="results/supervised")
    ap.add_argument("--plots", action="store_true")
    ap.add_argument("--check", action="store_true")
    args = ap.parse_args()
    runs = {}
    if os.path.exists(os.path.join(args.results, "summary.json")):  # one run directory
        s = json.load(open(os.path.join(args.results, "summary.json")))
        runs[s.get("name", os.path.basename(os.path.normpath(args.results)))] = s
    for n in RUNS + ["landmine_ella"]:
        path = os.path.join(args.results, n, "summary.json")
        if os.path.exists(path):
            runs[n] = json.load(open(path))
    if not runs:
        print("supervised_report: no summary.json under %s" % args.results, file=sys.stderr)
        return 2
    text = tables(args.results, runs) + "\n"
    target = os.path.join(args.results, "tables.md")
    if args.check:
        same = os.path.exists(target) and open(target).read() == text
        print("supervised_report: %s %s" % (target, "agrees" if same else "DIFFERS"))
        return 0 if same else 1
    open(target, "w").write(text)
    print("supervised_report: wrote %s" % target)
    if args.plots:
        plots(args.results, runs)
        print("supervised_report: wrote %s/plots/" % args.results)
    return 0


if __name__ == "__main__":
    sys.exit(main())
