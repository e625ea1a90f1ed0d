"""The figures of scripts/plot.py, from the runs' summary.json and meta.json.

Per run: learning curves and warm starts (phases.<phase>.<method>.curve
mean ± se), the zero-shot jumpstart (zero_shot.<method>.jumpstart), the
runtime (meta.json runtime), the appendix studies
(studies.<study>.<variant>.<method>.reward, with theta_init's level, zero-shot
method pg's reward) and the learned policies (policies.csv: points, not
statistics). Nothing here computes a statistic: a standard error that
summary.json leaves null (one trial) draws no band or error bar.

Every figure function returns a matplotlib Figure (not registered with
pyplot) or None when the run lacks its data; save() writes one. The same
colour marks a method in every figure.

Needs numpy and matplotlib.
"""
from __future__ import annotations

import io
import math
from dataclasses import dataclass
from typing import Callable, Iterator, List, Optional, Sequence, Tuple

import numpy as np
from matplotlib import ticker
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from tadell_results.io import Cell, Curve, RunDir, Runtime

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

Handles = List[Tuple[object, str]]  # a legend's (handle, label) pairs


def colour(m: str) -> Optional[str]:
    return COLOURS.get(m, None)


def label(m: str) -> str:
    return LABELS.get(m, m)


def method_key(m: str) -> tuple[int, str]:
    return (METHOD_ORDER.index(m) if m in METHOD_ORDER else len(METHOD_ORDER), m)


def _err(se: float) -> float:
    """An error bar's half-width: none where the s.e. is undefined (one trial)."""
    return se if math.isfinite(se) else 0.0


# ---------------------------------------------------------------------------
# What the figures of one run draw, each None when the run lacks it.


@dataclass(frozen=True)
class StudyData:
    """An appendix study: method -> variant -> zero-shot reward, and the
    level of theta_init (zero-shot method pg) to draw beside it."""
    stats: dict[str, dict[str, Cell]]
    theta_init: Optional[Cell]


@dataclass(frozen=True)
class PolicyData:
    """The first two policy parameters of every policy, per (method, split)."""
    cols: list[str]
    n_params: int
    pts: dict[tuple[str, str], np.ndarray]


@dataclass(frozen=True)
class RunData:
    directory: str
    basename: str
    name: str
    domain: str
    title: str
    learning: Optional[dict[str, Curve]]
    warm_start: Optional[dict[str, Curve]]
    zero_shot: Optional[dict[str, Cell]]  # jumpstart over theta_init, every method but pg
    runtime: Optional[Runtime]
    feature_subsets: Optional[StudyData]
    train_tasks: Optional[StudyData]
    policies: Optional[PolicyData]

    def order(self) -> tuple[int, str]:
        dom = DOMAIN_ORDER.index(self.domain) if self.domain in DOMAIN_ORDER else len(DOMAIN_ORDER)
        return (dom, self.basename)


def phase_data(run: RunDir, phase: str) -> Optional[dict[str, Curve]]:
    """Method -> curve of the phase; None unless a method other than lqr has one."""
    d = run.summary.phase(phase)
    return d if any(m != "lqr" for m in d) else None


def study_data(run: RunDir, study: str) -> Optional[StudyData]:
    by_variant = run.summary.study(study, "reward")
    if not by_variant:
        return None
    stats: dict[str, dict[str, Cell]] = {}
    for variant, methods in by_variant.items():
        for method, cell in methods.items():
            stats.setdefault(method, {})[variant] = cell
    return StudyData(stats, run.summary.zero_shot("reward").get("pg"))


def policies_data(run: RunDir) -> Optional[PolicyData]:
    rows = run.rows("policies")
    if not rows:
        return None
    cols = [c for c in rows[0] if c not in ("trial", "split", "task", "method")]
    if len(cols) < 2:
        return None
    pts: dict[tuple[str, str], list[tuple[float, float]]] = {}
    for r in rows:
        pts.setdefault((r["method"], r["split"]), []).append((float(r[cols[0]]), float(r[cols[1]])))
    return PolicyData(cols[:2], len(cols), {k: np.array(v) for k, v in pts.items()})


def run_data(run: RunDir) -> RunData:
    zero_shot = {m: c for m, c in run.summary.zero_shot("jumpstart").items() if m != "pg"}
    return RunData(run.directory, run.basename, run.name, run.domain,
                   DOMAIN_TITLES.get(run.domain, run.domain or run.name),
                   phase_data(run, "learning"), phase_data(run, "warm_start"), zero_shot or None, run.runtime,
                   study_data(run, "feature_subsets"), study_data(run, "train_tasks"), policies_data(run))


def feature_order(variants: Sequence[str]) -> list[str]:
    """Subsets by size, then by the order of the features in the largest subset (m, d, k)."""
    full = max((v.split("+") for v in variants), key=len)
    rank = {f: i for i, f in enumerate(full)}
    return sorted(variants, key=lambda v: (len(v.split("+")), [rank.get(f, len(rank)) for f in v.split("+")], v))


# ---------------------------------------------------------------------------
# Drawing on one axes: each returns the legend's (handle, label) pairs. A
# method's data line (not an error bar's caps) and bars carry the method as
# their gid, so that what was drawn can be read back.


def draw_curves(ax: Axes, data: dict[str, Curve]) -> Handles:
    handles: Handles = []
    for method in sorted(data, key=method_key):
        if method == "lqr":
            continue
        c = data[method]
        x = np.arange(len(c.mean))
        m = np.array(c.mean)
        se = np.array([_err(s) for s in c.se])
        h, = ax.plot(x, m, color=colour(method), linestyle=LINESTYLES.get(method, "-"), linewidth=1.6, gid=method)
        ax.fill_between(x, m - se, m + se, color=colour(method), alpha=0.18, linewidth=0)
        handles.append((h, label(method)))
    if "lqr" in data:
        # a fixed controller: its one measurement, at iteration 0
        h = ax.axhline(data["lqr"].first.mean, color=colour("lqr"), linestyle="--", linewidth=1.0, gid="lqr")
        handles.append((h, label("lqr")))
    ax.set_xlabel(ITERATIONS)
    ax.set_ylabel(REWARD)
    ax.grid(alpha=0.3)
    return handles


def bar_style(m: str) -> dict[str, object]:
    """LQR's bars are hatched on white, so that their black error bars show."""
    if m == "lqr":
        return {"facecolor": "white", "edgecolor": colour(m), "hatch": "///", "linewidth": 0.8}
    return {"color": colour(m)}


def draw_grouped_bars(ax: Axes, groups: Sequence[str], methods: Sequence[str],
                      stat: Callable[[str, str], Optional[Cell]], width: float = 0.8) -> Handles:
    """Bars at x = group index, one per method; stat(group, method) -> Cell or None."""
    n = max(len(methods), 1)
    w = width / n
    handles: Handles = []
    for j, m in enumerate(methods):
        xs, ys, es = [], [], []
        for i, g in enumerate(groups):
            s = stat(g, m)
            if s is not None:
                xs.append(i - width / 2 + (j + 0.5) * w)
                ys.append(s.mean)
                es.append(_err(s.se))
        if xs:
            h = ax.bar(xs, ys, w * 0.92, yerr=es, capsize=2, error_kw={"elinewidth": 0.8}, gid=m, **bar_style(m))
            handles.append((h, label(m)))
    ax.set_xticks(range(len(groups)))
    ax.grid(alpha=0.3, axis="y")
    return handles


def draw_zero_shot(ax: Axes, data: dict[str, Cell]) -> Handles:
    methods = sorted(data, key=method_key)
    for i, m in enumerate(methods):
        ax.bar(i, data[m].mean, yerr=_err(data[m].se), capsize=4, width=0.7, gid=m, **bar_style(m))
    ax.set_xticks(range(len(methods)))
    ax.set_xticklabels([label(m).replace(" (", "\n(") for m in methods], fontsize=8)
    ax.axhline(0, color="black", linewidth=0.8)
    ax.set_ylabel("zero-shot jumpstart over %s\n(average reward per step)" % THETA_INIT)
    ax.grid(alpha=0.3, axis="y")
    return []


def draw_runtime(ax: Axes, data: Runtime, total: bool = False) -> Handles:
    """Per-task CPU time (of the unit's one thread), or with `total` the total: runtime.csv defines
    seconds_per_task = seconds_total / n_tasks, so the total's mean and s.e.
    are n times the per-task ones of meta.json."""
    handles: Handles = []
    for m in sorted(data.per_task, key=method_key):
        ns = sorted(data.per_task[m])
        k = [float(n) if total else 1.0 for n in ns]
        cells = [data.per_task[m][n] for n in ns]
        h = ax.errorbar(ns, [f * c.mean for f, c in zip(k, cells)], yerr=[f * _err(c.se) for f, c in zip(k, cells)],
                        color=colour(m), marker="o", markersize=4, capsize=3)
        h.lines[0].set_gid(m)
        handles.append((h, label(m)))
    ax.set_yscale("log")
    ax.yaxis.set_major_locator(ticker.LogLocator(subs=(1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(ticker.FuncFormatter(lambda y, _: "%g" % y))
    ax.yaxis.set_minor_formatter(ticker.NullFormatter())
    ax.set_xlabel("number of tasks")
    ax.xaxis.set_major_locator(ticker.MaxNLocator(integer=True))
    ax.set_ylabel("total CPU time (s, one thread)" if total else "CPU time per task (s, one thread)")
    ax.grid(alpha=0.3, which="both")
    return handles


def draw_theta_init(ax: Axes, level: Optional[Cell]) -> Handles:
    if level is None:
        return []
    h = ax.axhline(level.mean, color=colour("pg"), linestyle=":", linewidth=1.5, gid="theta_init")
    return [(h, "%s (no training)" % THETA_INIT)]


def draw_feature_subsets(ax: Axes, data: StudyData) -> Handles:
    stats = data.stats
    variants = feature_order(sorted({v for by_v in stats.values() for v in by_v}))
    methods = sorted(stats, key=method_key)
    handles = draw_grouped_bars(ax, variants, methods, lambda g, m: stats[m].get(g))
    ax.set_xticklabels(["{%s}" % v.replace("+", ", ") for v in variants], fontsize=8)
    ax.set_xlabel("descriptor features used")
    ax.set_ylabel(ZS_REWARD)
    handles += draw_theta_init(ax, data.theta_init)
    return handles


def draw_train_tasks(ax: Axes, data: StudyData) -> Handles:
    handles: Handles = []
    stats = data.stats
    methods = sorted(stats, key=method_key)
    xs = sorted({float(n) for by_n in stats.values() for n in by_n})
    shift = 0.01 * (xs[-1] - xs[0] if len(xs) > 1 else 1.0)  # error bars of the methods side by side
    for j, m in enumerate(methods):
        ns = sorted(stats[m], key=float)
        dx = (j - (len(methods) - 1) / 2) * shift
        h = ax.errorbar([float(n) + dx for n in ns], [stats[m][n].mean for n in ns],
                        yerr=[_err(stats[m][n].se) for n in ns], color=colour(m), linestyle=LINESTYLES.get(m, "-"),
                        marker="o", markersize=4, capsize=3)
        h.lines[0].set_gid(m)
        handles.append((h, label(m)))
    handles += draw_theta_init(ax, data.theta_init)
    ax.set_xlabel("number of training tasks")
    ax.xaxis.set_major_locator(ticker.MaxNLocator(integer=True))
    ax.set_ylabel(ZS_REWARD)
    ax.grid(alpha=0.3)
    return handles


def draw_policies(ax: Axes, data: PolicyData) -> Handles:
    pts = data.pts
    methods = sorted({m for m, _ in pts}, key=method_key)
    handles: Handles = []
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
    ax.set_xlabel("%s (policy parameter 1 of %d)" % (data.cols[0], data.n_params))
    ax.set_ylabel("%s (parameter 2)" % data.cols[1])
    ax.grid(alpha=0.3)
    return handles


# ---------------------------------------------------------------------------
# Figures.


def save(fig: Figure, path: str) -> None:
    """PNG at DPI, reduced to a 256-colour palette when Pillow is there (a
    scatter of thousands of anti-aliased points is then ~3x smaller)."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=DPI, bbox_inches="tight")
    try:
        from PIL import Image
        Image.open(io.BytesIO(buf.getvalue())).convert("RGB").quantize(256, method=2).save(path, optimize=True)
    except ImportError:
        with open(path, "wb") as f:
            f.write(buf.getvalue())


def single_figure(draw: Callable[[Axes, object], Handles], data: object, title: str,
                  figsize: tuple[float, float] = (6.4, 4.0)) -> Optional[Figure]:
    if data is None:
        return None
    fig = Figure(figsize=figsize)
    ax = fig.subplots()
    handles = draw(ax, data)
    ax.set_title(title, fontsize=11)
    if handles:
        ax.legend(*zip(*handles), fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    return fig


def merge_handles(lists: Sequence[Handles]) -> tuple[list[object], list[str]]:
    seen: dict[str, object] = {}
    for hs in lists:
        for h, lab in hs:
            seen.setdefault(lab, h)
    return list(seen.values()), list(seen.keys())


def panel_figure(items: Sequence[tuple[str, object]], draw: Callable[[Axes, object], Handles], suptitle: str,
                 panel_size: tuple[float, float] = (4.4, 3.3)) -> Optional[Figure]:
    """items: [(panel title, data)], one panel each, one legend below them all."""
    items = [(t, d) for t, d in items if d is not None]
    if not items:
        return None
    n = len(items)
    ncols = 2 if n == 4 else min(n, 3)
    nrows = math.ceil(n / ncols)
    fig = Figure(figsize=(panel_size[0] * ncols, panel_size[1] * nrows + 0.5))
    axes = fig.subplots(nrows, ncols, squeeze=False)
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
    return fig


def run_figures(run: RunData) -> Iterator[tuple[str, Figure]]:
    """(file stem, figure) of every figure of one run that has data."""
    t = run.title
    figures = [
        ("learning", lambda: single_figure(draw_curves, run.learning, "%s: learning curves (training tasks)" % t)),
        ("warm_start", lambda: single_figure(draw_curves, run.warm_start, "%s: warm starts (test tasks)" % t)),
        ("zero_shot", lambda: single_figure(draw_zero_shot, run.zero_shot, "%s: zero-shot transfer (test tasks)" % t,
                                            figsize=(5.2, 4.0))),
        ("runtime", lambda: single_figure(draw_runtime, run.runtime, "%s: runtime" % t, figsize=(5.2, 4.0))),
        ("feature_subsets", lambda: single_figure(draw_feature_subsets, run.feature_subsets,
                                                  "%s: zero-shot reward by descriptor features" % t)),
        ("train_tasks", lambda: single_figure(draw_train_tasks, run.train_tasks,
                                              "%s: zero-shot reward by number of training tasks" % t)),
        ("policies", lambda: single_figure(draw_policies, run.policies,
                                           "%s: learned policies (first two parameters)" % t, figsize=(5.6, 4.4))),
    ]
    for stem, make in figures:  # one figure alive at a time
        fig = make()
        if fig is not None:
            yield stem, fig


def runtime_figure(runs: Sequence[RunData]) -> Optional[Figure]:
    """Figure 2 from the run with the most task counts (the dedicated runtime study)."""
    timed = [r for r in runs if r.runtime]
    if not timed:
        return None
    r = max(timed, key=lambda r: (len({n for by_n in r.runtime.per_task.values() for n in by_n}), r.name == "runtime"))
    fig = Figure(figsize=(9.0, 3.6))
    axes = fig.subplots(1, 2)
    handles = draw_runtime(axes[0], r.runtime)
    draw_runtime(axes[1], r.runtime, total=True)
    axes[0].set_title("per task", fontsize=10)
    axes[1].set_title("total", fontsize=10)
    fig.suptitle("Figure 2: runtime (%s, run %s)" % (r.title, r.name), fontsize=12)
    fig.tight_layout()
    fig.legend(*zip(*handles), loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=len(handles),
               fontsize=8, frameon=False)
    return fig


def zero_shot_figure(zs: Sequence[tuple[str, dict[str, Cell]]]) -> Optional[Figure]:
    """Figure 3a: [(domain title, method -> jumpstart)], grouped by domain."""
    if not zs:
        return None
    methods = sorted({m for _, d in zs for m in d}, key=method_key)
    fig = Figure(figsize=(max(5.0, 1.5 * len(zs) + 2.5), 3.8))
    ax = fig.subplots()
    by_title = dict(zs)
    handles = draw_grouped_bars(ax, [t for t, _ in zs], methods, lambda g, m: by_title[g].get(m))
    ax.set_xticklabels([t for t, _ in zs], fontsize=9)
    ax.axhline(0, color="black", linewidth=0.8)
    ax.set_ylabel("zero-shot jumpstart over %s\n(average reward per step)" % THETA_INIT)
    ax.set_title("Figure 3a: zero-shot jumpstart on the test tasks", fontsize=11)
    ax.legend(*zip(*handles), fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    return fig


def paper_figures(runs: Sequence[RunData]) -> Iterator[tuple[str, Figure]]:
    """(file stem, figure) of the paper's figures, one panel per domain (runs
    sorted by RunData.order)."""
    def panels(attr: str, keep: Callable[[RunData], bool] = lambda r: True) -> list[tuple[str, object]]:
        """(title, data) of every run that has this figure's data; a domain
        that has several such runs names the run too."""
        rs = [r for r in runs if keep(r) and getattr(r, attr)]
        titles = [r.title for r in rs]
        return [(r.title if titles.count(r.title) == 1 else "%s (%s)" % (r.title, r.name), getattr(r, attr))
                for r in rs]

    figures = [
        ("fig1_learning", lambda: panel_figure(panels("learning"), draw_curves,
                                               "Figure 1: learning curves on the training tasks")),
        ("fig2_runtime", lambda: runtime_figure(runs)),
        ("fig3a_zero_shot", lambda: zero_shot_figure(panels("zero_shot"))),
        ("fig3_warm_start", lambda: panel_figure(panels("warm_start", lambda r: r.domain != "quadrotor"), draw_curves,
                                                 "Figure 3: warm starts from the zero-shot policies (test tasks)")),
        ("fig4_quadrotor_warm_start", lambda: panel_figure(
            panels("warm_start", lambda r: r.domain == "quadrotor"), draw_curves,
            "Figure 4: warm start learning on quadrotor control", panel_size=(6.4, 4.0))),
        ("fig5_feature_subsets", lambda: panel_figure(
            panels("feature_subsets"), draw_feature_subsets,
            "Figure 5: zero-shot reward with subsets of the descriptor features", panel_size=(6.0, 3.6))),
        ("fig6_train_tasks", lambda: panel_figure(panels("train_tasks"), draw_train_tasks,
                                                  "Figure 6: zero-shot reward against the number of training tasks")),
        ("fig7_policies", lambda: panel_figure(panels("policies"), draw_policies,
                                               "Figure 7: learned policies (first two parameters)",
                                               panel_size=(4.4, 3.6))),
    ]
    for stem, make in figures:
        fig = make()
        if fig is not None:
            yield stem, fig
