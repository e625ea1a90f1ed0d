#!/usr/bin/env python3
"""Figures from tadell results directories (reads only their CSV and JSON files).

One run (RESULTS_DIR holds summary.json), into --out (default RESULTS_DIR/plots):

  learning.png         Figure 1: PG from each method's policy on the training tasks
  warm_start.png       Figures 3b-d / 4: PG from each zero-shot policy on the test tasks
  zero_shot.png        Figure 3a: zero-shot jumpstart over theta_init per method
  runtime.png          Figure 2: wall time per task against the number of tasks
  feature_subsets.png  Figure 5: zero-shot reward with each subset of descriptor features
  train_tasks.png      Figure 6: zero-shot reward against the number of training tasks
  policies.png         Figure 7: the first two parameters of every learned policy

Several runs (RESULTS_DIR holds no summary.json but subdirectories that do,
e.g. results/paper/{sm,cartpole,bicycle,quadrotor,runtime}): each run's
figures into OUT/<sub>/, and the paper's figures, one panel per domain, into
OUT (default RESULTS_DIR/plots): fig1_learning, fig2_runtime, fig3a_zero_shot,
fig3_warm_start (every domain but the quadrotor), fig4_quadrotor_warm_start,
fig5_feature_subsets, fig6_train_tasks, fig7_policies (.png).

Statistics (SPEC section 5): per trial, the mean over tasks; across trials,
the mean and standard error (ddof = 1), as the C++ summary computes them.
Each figure is drawn only when its data is there; X.csv is read if present,
else X.csv.gz. The same colour marks a method in every figure.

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
    from matplotlib.lines import Line2D
    from matplotlib import ticker
except ImportError:
    _reexec_with_system_python()

import argparse
import csv
import gzip
import io
import json
import math
from collections import defaultdict

COLOURS = {"pg": "#444444", "alpha": "#9467bd", "pg_ella": "#1f77b4", "tadell": "#d62728",
           "go_mtl": "#17becf", "tademtl": "#ff7f0e", "sinapov": "#2ca02c", "lqr": "#000000"}
LABELS = {"pg": "PG", "alpha": r"$\alpha^{(t)}$ (single-task PG)", "pg_ella": "PG-ELLA",
          "tadell": "TaDeLL", "go_mtl": "GO-MTL", "tademtl": "TaDeMTL", "sinapov": "Sinapov et al.",
          "lqr": "LQR (model-based)"}
# Figure 1's caption: multi-task solid, lifelong dashed, single-task dotted.
LINESTYLES = {"pg": ":", "pg_ella": "--", "tadell": "--", "go_mtl": "-", "tademtl": "-",
              "sinapov": "-."}
METHOD_ORDER = ["pg", "alpha", "pg_ella", "tadell", "go_mtl", "tademtl", "sinapov", "lqr"]
DOMAIN_ORDER = ["sm", "cartpole", "bicycle", "quadrotor"]
DOMAIN_TITLES = {"sm": "Spring-mass-damper", "cartpole": "Cart-pole", "bicycle": "Bicycle",
                 "quadrotor": "Quadrotor"}
THETA_INIT = r"$\theta_{\mathrm{init}}$"

REWARD = r"average reward per step ($-\|x\| - c_u\|a\|$)"
ZS_REWARD = "zero-shot average reward per step"
ITERATIONS = "policy-gradient iterations"
DPI = 110


def colour(m):
    return COLOURS.get(m, None)


def label(m):
    return LABELS.get(m, m)


def method_key(m):
    return (METHOD_ORDER.index(m) if m in METHOD_ORDER else len(METHOD_ORDER), m)


def read_rows(d, name):
    """Rows of d/name.csv (or d/name.csv.gz) as dicts; None when neither exists."""
    path = os.path.join(d, name + ".csv")
    if os.path.exists(path):
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    if os.path.exists(path + ".gz"):
        with gzip.open(path + ".gz", "rt", newline="") as f:
            return list(csv.DictReader(io.StringIO(f.read())))
    return None


def mean_se(a):
    """Mean and standard error (ddof = 1) over axis 0 (trials)."""
    a = np.asarray(a, dtype=float)
    m = a.mean(axis=0)
    se = a.std(axis=0, ddof=1) / np.sqrt(a.shape[0]) if a.shape[0] > 1 else np.zeros_like(m)
    return m, se


def trial_stat(by_trial):
    """by_trial: trial -> list of task values. Mean, s.e. of the per-trial task means."""
    return mean_se([np.mean(v) for _, v in sorted(by_trial.items())])


# ---------------------------------------------------------------------------
# Data of each figure: a function of the run's rows, None when absent.

def curves_data(rows):
    """(phase, method) -> (iterations, array trials x iterations of the per-trial task mean)."""
    acc = defaultdict(lambda: defaultdict(lambda: defaultdict(list)))
    for r in rows or []:
        acc[(r["phase"], r["method"])][int(r["trial"])][int(r["iteration"])].append(float(r["reward"]))
    out = {}
    for key, trials in acc.items():
        its = sorted({i for t in trials.values() for i in t})
        out[key] = (np.array(its), np.array([[np.mean(trials[t][i]) if trials[t].get(i) else np.nan
                                              for i in its] for t in sorted(trials)]))
    return out


def phase_data(curves, phase):
    d = {m: v for (p, m), v in curves.items() if p == phase}
    return d if any(m != "lqr" for m in d) else None


def bar_stats(rows, value, method_filter=lambda m: True):
    """method -> (mean, se) over trials of the per-trial task mean of column `value`."""
    acc = defaultdict(lambda: defaultdict(list))
    for r in rows or []:
        if method_filter(r["method"]):
            acc[r["method"]][int(r["trial"])].append(float(r[value]))
    return {m: trial_stat(v) for m, v in acc.items()}


def zero_shot_data(rows):
    d = bar_stats(rows, "jumpstart", lambda m: m != "pg")
    return d or None


def theta_init_level(zs_rows):
    """Mean, s.e. of theta_init's zero-shot reward (zero_shot.csv method pg), or None."""
    d = bar_stats(zs_rows, "reward", lambda m: m == "pg")
    return d.get("pg")


def runtime_data(rows):
    if not rows:
        return None
    acc = defaultdict(lambda: defaultdict(list))
    for r in rows:
        acc[r["method"]][int(r["n_tasks"])].append((float(r["seconds_per_task"]), float(r["seconds_total"])))
    return acc


def study_data(studies, zs_rows, study):
    """method -> {variant: (mean, se)} of the zero-shot reward, plus theta_init's level."""
    acc = defaultdict(lambda: defaultdict(lambda: defaultdict(list)))
    for r in studies or []:
        if r["study"] == study:
            acc[r["method"]][r["variant"]][int(r["trial"])].append(float(r["reward"]))
    if not acc:
        return None
    stats = {m: {v: trial_stat(t) for v, t in by_v.items()} for m, by_v in acc.items()}
    return {"stats": stats, "theta_init": theta_init_level(zs_rows)}


def feature_order(variants):
    """Subsets by size, then by the order of the features in the largest subset (m, d, k)."""
    full = max((v.split("+") for v in variants), key=len)
    rank = {f: i for i, f in enumerate(full)}
    return sorted(variants, key=lambda v: (len(v.split("+")), [rank.get(f, len(rank)) for f in v.split("+")], v))


def policies_data(rows):
    if not rows:
        return None
    cols = [c for c in rows[0] if c not in ("trial", "split", "task", "method")]
    if len(cols) < 2:
        return None
    pts = defaultdict(list)
    for r in rows:
        pts[(r["method"], r["split"])].append((float(r[cols[0]]), float(r[cols[1]])))
    return {"cols": cols[:2], "n_params": len(cols), "pts": {k: np.array(v) for k, v in pts.items()}}


# ---------------------------------------------------------------------------
# Drawing on one axes: each returns the legend's (handle, label) pairs.

def draw_curves(ax, data):
    handles = []
    for method in sorted(data, key=method_key):
        if method == "lqr":
            continue
        x, a = data[method]
        m, se = mean_se(a)
        h, = ax.plot(x, m, color=colour(method), linestyle=LINESTYLES.get(method, "-"), linewidth=1.6)
        ax.fill_between(x, m - se, m + se, color=colour(method), alpha=0.18, linewidth=0)
        handles.append((h, label(method)))
    if "lqr" in data:
        # the mean over trials of the per-trial task mean at iteration 0
        h = ax.axhline(np.nanmean(data["lqr"][1][:, 0]), color=colour("lqr"), linestyle="--", linewidth=1.0)
        handles.append((h, label("lqr")))
    ax.set_xlabel(ITERATIONS)
    ax.set_ylabel(REWARD)
    ax.grid(alpha=0.3)
    return handles


def draw_grouped_bars(ax, groups, methods, stat, width=0.8):
    """Bars at x = group index, one per method; stat(group, method) -> (mean, se) or None."""
    n = max(len(methods), 1)
    w = width / n
    handles = []
    for j, m in enumerate(methods):
        xs, ys, es = [], [], []
        for i, g in enumerate(groups):
            s = stat(g, m)
            if s is not None:
                xs.append(i - width / 2 + (j + 0.5) * w)
                ys.append(float(s[0]))
                es.append(float(s[1]))
        if xs:
            h = ax.bar(xs, ys, w * 0.92, yerr=es, capsize=2, error_kw={"elinewidth": 0.8}, **bar_style(m))
            handles.append((h, label(m)))
    ax.set_xticks(range(len(groups)))
    ax.grid(alpha=0.3, axis="y")
    return handles


def bar_style(m):
    """LQR's bars are hatched on white, so that their black error bars show."""
    if m == "lqr":
        return {"facecolor": "white", "edgecolor": colour(m), "hatch": "///", "linewidth": 0.8}
    return {"color": colour(m)}


def draw_zero_shot(ax, data):
    methods = sorted(data, key=method_key)
    for i, m in enumerate(methods):
        ax.bar(i, data[m][0], yerr=data[m][1], capsize=4, width=0.7, **bar_style(m))
    ax.set_xticks(range(len(methods)))
    ax.set_xticklabels([label(m).replace(" (", "\n(") for m in methods], fontsize=8)
    ax.axhline(0, color="black", linewidth=0.8)
    ax.set_ylabel("zero-shot jumpstart over %s\n(average reward per step)" % THETA_INIT)
    ax.grid(alpha=0.3, axis="y")
    return []


def draw_runtime(ax, data, column=0):
    handles = []
    for m in sorted(data, key=method_key):
        ns = sorted(data[m])
        stats = [mean_se([v[column] for v in data[m][n]]) for n in ns]
        h = ax.errorbar(ns, [s[0] for s in stats], yerr=[s[1] for s in stats], color=colour(m),
                        marker="o", markersize=4, capsize=3)
        handles.append((h, label(m)))
    ax.set_yscale("log")
    ax.yaxis.set_major_locator(ticker.LogLocator(subs=(1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(ticker.FuncFormatter(lambda y, _: "%g" % y))
    ax.yaxis.set_minor_formatter(ticker.NullFormatter())
    ax.set_xlabel("number of tasks")
    ax.xaxis.set_major_locator(ticker.MaxNLocator(integer=True))
    ax.set_ylabel("wall time per task (s, one thread)" if column == 0 else "total wall time (s, one thread)")
    ax.grid(alpha=0.3, which="both")
    return handles


def draw_theta_init(ax, level):
    if level is None:
        return []
    h = ax.axhline(level[0], color=colour("pg"), linestyle=":", linewidth=1.5)
    return [(h, "%s (no training)" % THETA_INIT)]


def draw_feature_subsets(ax, data):
    stats = data["stats"]
    variants = feature_order({v for by_v in stats.values() for v in by_v})
    methods = sorted(stats, key=method_key)
    handles = draw_grouped_bars(ax, variants, methods, lambda g, m: stats[m].get(g))
    ax.set_xticklabels(["{%s}" % v.replace("+", ", ") for v in variants], fontsize=8)
    ax.set_xlabel("descriptor features used")
    ax.set_ylabel(ZS_REWARD)
    handles += draw_theta_init(ax, data["theta_init"])
    return handles


def draw_train_tasks(ax, data):
    handles = []
    stats = data["stats"]
    methods = sorted(stats, key=method_key)
    xs = sorted({float(n) for by_n in stats.values() for n in by_n})
    shift = 0.01 * (xs[-1] - xs[0] if len(xs) > 1 else 1.0)  # error bars of the methods side by side
    for j, m in enumerate(methods):
        ns = sorted(stats[m], key=float)
        dx = (j - (len(methods) - 1) / 2) * shift
        h = ax.errorbar([float(n) + dx for n in ns], [stats[m][n][0] for n in ns], yerr=[stats[m][n][1] for n in ns],
                        color=colour(m), linestyle=LINESTYLES.get(m, "-"), marker="o", markersize=4, capsize=3)
        handles.append((h, label(m)))
    handles += draw_theta_init(ax, data["theta_init"])
    ax.set_xlabel("number of training tasks")
    ax.xaxis.set_major_locator(ticker.MaxNLocator(integer=True))
    ax.set_ylabel(ZS_REWARD)
    ax.grid(alpha=0.3)
    return handles


def draw_policies(ax, data):
    pts = data["pts"]
    methods = sorted({m for m, _ in pts}, key=method_key)
    handles = []
    n = sum(len(p) for p in pts.values())
    k = max(0.35, min(1.0, math.sqrt(300.0 / max(n, 1))))  # smaller markers when there are many
    for m in methods:
        c = colour(m)
        if (m, "train") in pts:
            p = pts[(m, "train")]
            if m == "alpha":  # L s(t) sits on alpha(t) when the dictionary fits: a ring shows both
                ax.scatter(p[:, 0], p[:, 1], s=46 * k, facecolors="none", edgecolors=c, linewidths=1.1 * k, zorder=2)
            else:
                ax.scatter(p[:, 0], p[:, 1], s=13 * k, color=c, alpha=0.75, linewidths=0, zorder=3)
        if (m, "test") in pts:
            p = pts[(m, "test")]
            ax.scatter(p[:, 0], p[:, 1], s=30 * k, color=c, marker="x", linewidths=1.2 * k, zorder=4)
        handles.append((Line2D([], [], color=c, marker="s", linestyle="", markersize=6), label(m)))
    handles.append((Line2D([], [], color="grey", marker="o", linestyle="", markersize=4), "training tasks"))
    handles.append((Line2D([], [], color="grey", marker="x", linestyle="", markersize=6),
                    "test tasks (zero-shot)"))
    ax.set_xlabel("%s (policy parameter 1 of %d)" % (data["cols"][0], data["n_params"]))
    ax.set_ylabel("%s (parameter 2)" % data["cols"][1])
    ax.grid(alpha=0.3)
    return handles


# ---------------------------------------------------------------------------
# Figures.

def save(fig, path, written):
    """PNG at DPI, reduced to a 256-colour palette when Pillow is there (a
    scatter of thousands of anti-aliased points is then ~3x smaller)."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=DPI, bbox_inches="tight")
    plt.close(fig)
    try:
        from PIL import Image
        Image.open(io.BytesIO(buf.getvalue())).convert("RGB").quantize(256, method=2).save(path, optimize=True)
    except ImportError:
        with open(path, "wb") as f:
            f.write(buf.getvalue())
    written.append(path)


def single_figure(draw, data, title, path, written, figsize=(6.4, 4.0)):
    if data is None:
        return
    fig, ax = plt.subplots(figsize=figsize)
    handles = draw(ax, data)
    ax.set_title(title, fontsize=11)
    if handles:
        ax.legend(*zip(*handles), fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    save(fig, path, written)


def merge_handles(lists):
    seen = {}
    for hs in lists:
        for h, lab in hs:
            seen.setdefault(lab, h)
    return list(seen.values()), list(seen.keys())


def panel_figure(items, draw, suptitle, path, written, panel_size=(4.4, 3.3)):
    """items: [(panel title, data)], one panel each, one legend below them all."""
    items = [(t, d) for t, d in items if d is not None]
    if not items:
        return
    n = len(items)
    ncols = 2 if n == 4 else min(n, 3)
    nrows = math.ceil(n / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(panel_size[0] * ncols, panel_size[1] * nrows + 0.5),
                             squeeze=False)
    lists = []
    for ax, (title, data) in zip(axes.flat, items):
        lists.append(draw(ax, data))
        ax.set_title(title, fontsize=10)
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    fig.suptitle(suptitle, fontsize=12)
    fig.tight_layout()
    handles, labels = merge_handles(lists)
    if handles:
        fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.0),
                   ncol=len(handles) if len(handles) <= 7 else math.ceil(len(handles) / 2), fontsize=8,
                   frameon=False)
    save(fig, path, written)


class Run:
    """One results directory written by `tadell run`."""

    def __init__(self, d):
        self.dir = d
        with open(os.path.join(d, "summary.json")) as f:
            s = json.load(f)
        self.domain = s.get("domain", "")
        self.name = s.get("name", os.path.basename(os.path.normpath(d)))
        self.title = DOMAIN_TITLES.get(self.domain, self.domain or self.name)
        curves = curves_data(read_rows(d, "curves"))
        zs = read_rows(d, "zero_shot")
        studies = read_rows(d, "studies")
        self.learning = phase_data(curves, "learning")
        self.warm_start = phase_data(curves, "warm_start")
        self.zero_shot = zero_shot_data(zs)
        self.runtime = runtime_data(read_rows(d, "runtime"))
        self.feature_subsets = study_data(studies, zs, "feature_subsets")
        self.train_tasks = study_data(studies, zs, "train_tasks")
        self.policies = policies_data(read_rows(d, "policies"))

    def order(self):
        dom = DOMAIN_ORDER.index(self.domain) if self.domain in DOMAIN_ORDER else len(DOMAIN_ORDER)
        return (dom, os.path.basename(os.path.normpath(self.dir)))


def run_figures(run, out, written):
    os.makedirs(out, exist_ok=True)
    t = run.title
    single_figure(draw_curves, run.learning, "%s: learning curves (training tasks)" % t,
                  os.path.join(out, "learning.png"), written)
    single_figure(draw_curves, run.warm_start, "%s: warm starts (test tasks)" % t,
                  os.path.join(out, "warm_start.png"), written)
    single_figure(draw_zero_shot, run.zero_shot, "%s: zero-shot transfer (test tasks)" % t,
                  os.path.join(out, "zero_shot.png"), written, figsize=(5.2, 4.0))
    single_figure(draw_runtime, run.runtime, "%s: runtime" % t, os.path.join(out, "runtime.png"), written,
                  figsize=(5.2, 4.0))
    single_figure(draw_feature_subsets, run.feature_subsets, "%s: zero-shot reward by descriptor features" % t,
                  os.path.join(out, "feature_subsets.png"), written)
    single_figure(draw_train_tasks, run.train_tasks, "%s: zero-shot reward by number of training tasks" % t,
                  os.path.join(out, "train_tasks.png"), written)
    single_figure(draw_policies, run.policies, "%s: learned policies (first two parameters)" % t,
                  os.path.join(out, "policies.png"), written, figsize=(5.6, 4.4))


def paper_figures(runs, out, written):
    """The paper's figures, one panel per domain (runs sorted by domain)."""
    def panels(attr, keep=lambda r: True):
        """(title, data) of every run that has this figure's data; a domain
        that has several such runs names the run too."""
        rs = [r for r in runs if keep(r) and getattr(r, attr)]
        titles = [r.title for r in rs]
        return [(r.title if titles.count(r.title) == 1 else "%s (%s)" % (r.title, r.name), getattr(r, attr))
                for r in rs]

    panel_figure(panels("learning"), draw_curves, "Figure 1: learning curves on the training tasks",
                 os.path.join(out, "fig1_learning.png"), written)

    timed = [r for r in runs if r.runtime]
    if timed:
        # the run with the most task counts (the dedicated runtime study)
        r = max(timed, key=lambda r: (len({n for by_n in r.runtime.values() for n in by_n}), r.name == "runtime"))
        fig, axes = plt.subplots(1, 2, figsize=(9.0, 3.6))
        handles = draw_runtime(axes[0], r.runtime, 0)
        draw_runtime(axes[1], r.runtime, 1)
        axes[0].set_title("per task", fontsize=10)
        axes[1].set_title("total", fontsize=10)
        fig.suptitle("Figure 2: runtime (%s, run %s)" % (r.title, r.name), fontsize=12)
        fig.tight_layout()
        fig.legend(*zip(*handles), loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=len(handles),
                   fontsize=8, frameon=False)
        save(fig, os.path.join(out, "fig2_runtime.png"), written)

    zs = panels("zero_shot")
    if zs:
        methods = sorted({m for _, d in zs for m in d}, key=method_key)
        fig, ax = plt.subplots(figsize=(max(5.0, 1.5 * len(zs) + 2.5), 3.8))
        handles = draw_grouped_bars(ax, [t for t, _ in zs], methods, lambda g, m: dict(zs)[g].get(m))
        ax.set_xticklabels([t for t, _ in zs], fontsize=9)
        ax.axhline(0, color="black", linewidth=0.8)
        ax.set_ylabel("zero-shot jumpstart over %s\n(average reward per step)" % THETA_INIT)
        ax.set_title("Figure 3a: zero-shot jumpstart on the test tasks", fontsize=11)
        ax.legend(*zip(*handles), fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
        save(fig, os.path.join(out, "fig3a_zero_shot.png"), written)

    panel_figure(panels("warm_start", lambda r: r.domain != "quadrotor"), draw_curves,
                 "Figure 3: warm starts from the zero-shot policies (test tasks)",
                 os.path.join(out, "fig3_warm_start.png"), written)
    quad = panels("warm_start", lambda r: r.domain == "quadrotor")
    if quad:
        panel_figure(quad, draw_curves,
                     "Figure 4: warm start learning on quadrotor control",
                     os.path.join(out, "fig4_quadrotor_warm_start.png"), written, panel_size=(6.4, 4.0))
    panel_figure(panels("feature_subsets"), draw_feature_subsets,
                 "Figure 5: zero-shot reward with subsets of the descriptor features",
                 os.path.join(out, "fig5_feature_subsets.png"), written, panel_size=(6.0, 3.6))
    panel_figure(panels("train_tasks"), draw_train_tasks,
                 "Figure 6: zero-shot reward against the number of training tasks",
                 os.path.join(out, "fig6_train_tasks.png"), written)
    panel_figure(panels("policies"), draw_policies, "Figure 7: learned policies (first two parameters)",
                 os.path.join(out, "fig7_policies.png"), written, panel_size=(4.4, 3.6))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("results_dir")
    ap.add_argument("--out", help="output directory (default: RESULTS_DIR/plots)")
    args = ap.parse_args()
    d = args.results_dir
    out = args.out or os.path.join(d, "plots")
    written = []
    if os.path.exists(os.path.join(d, "summary.json")):
        run_figures(Run(d), out, written)
    else:
        subs = sorted(s for s in os.listdir(d) if os.path.exists(os.path.join(d, s, "summary.json")))
        if not subs:
            sys.exit("plot.py: %s holds no summary.json, nor do its subdirectories" % d)
        runs = sorted((Run(os.path.join(d, s)) for s in subs), key=Run.order)
        for r in runs:
            run_figures(r, os.path.join(out, os.path.basename(os.path.normpath(r.dir))), written)
        os.makedirs(out, exist_ok=True)
        paper_figures(runs, out, written)
    for p in written:
        print(p)
    if not written:
        print("plot.py: no figure has data in %s" % d)
    return 0


if __name__ == "__main__":
    sys.exit(main())
