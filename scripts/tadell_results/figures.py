"""The figures of scripts/plot.py, from the runs' summary.json and meta.json.

Per run: learning curves and warm starts (phases.<phase>.<method>.curve),
the zero-shot jumpstart (zero_shot.<method>.jumpstart), the runtime
(meta.json runtime), the appendix studies (studies.feature_subsets.<variant>
.<method>.jumpstart; studies.train_tasks.<n>.<method>.reward, with theta_init's
level, zero-shot method pg's reward) and the learned policies (policies.csv:
points, not statistics).

Nothing here computes a statistic. Every mean is summary.json's (meta.json's
for the runtime) as read; every interval is summary.json's 95% bootstrap
interval (`ci`, `curve.ci_lo`/`ci_hi`) where it holds one and `interval` is
"ci" (the default), else the mean ± its stored s.e. (the studies and the
runtime have no bootstrap interval). A cell of fewer than 2 trials draws no
interval. Every figure states the number of trials and what its bands or
error bars are.

Several runs can be drawn in one figure (plot.py DIR1 DIR2 ...): a Group
holds them, each with its Source (the directory's label, and its index, which
picks a line style or marker); the colour is always the method's (COLOURS,
Okabe-Ito), so a method has one colour in every figure.

Every figure function returns a matplotlib Figure (not registered with
pyplot) or None when the runs lack its data; save() writes one as PNG, PDF or
SVG (by the file's extension). What was drawn can be read back: a method's
data line (or points) carries gid = the method (with several runs, gid =
"<directory label>:<method>"), its band gid + "/band", its error bars
gid + "/interval".

Needs numpy and matplotlib.
"""
from __future__ import annotations

import io
import math
import os
import zlib
from dataclasses import dataclass, field
from typing import Callable, Iterator, Optional, Sequence, Tuple, Union

import numpy as np
from matplotlib import ticker
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from tadell_results.io import Cell, Curve, RunDir, Runtime, domain_rank

# Okabe & Ito, "Color Universal Design" (2002/2008): eight colours that stay
# distinct under the common colour-vision deficiencies. One colour per
# method, in every figure; the descriptor methods warm (TaDeLL, TaDeMTL),
# their descriptor-free counterparts blue (PG-ELLA, GO-MTL).
OKABE_ITO = {"black": "#000000", "orange": "#E69F00", "sky_blue": "#56B4E9", "bluish_green": "#009E73",
             "yellow": "#F0E442", "blue": "#0072B2", "vermillion": "#D55E00", "reddish_purple": "#CC79A7"}
COLOURS = {"pg": OKABE_ITO["black"], "alpha": OKABE_ITO["reddish_purple"], "pg_ella": OKABE_ITO["blue"],
           "tadell": OKABE_ITO["vermillion"], "go_mtl": OKABE_ITO["sky_blue"], "tademtl": OKABE_ITO["orange"],
           "sinapov": OKABE_ITO["bluish_green"], "descriptor_ridge": "#882255",  # Tol muted wine
           "lqr": "#8C8C8C"}
# A method not listed above: one of Paul Tol's "muted" colours (also
# colour-blind safe), chosen by a hash of its name, so it too is the same in
# every figure.
FALLBACK_COLOURS = ["#332288", "#117733", "#882255", "#44AA99", "#999933", "#AA4499", "#DDCC77"]
LABELS = {"pg": "PG", "alpha": r"$\alpha^{(t)}$ (single-task PG)", "pg_ella": "PG-ELLA",
          "tadell": "TaDeLL", "go_mtl": "GO-MTL", "tademtl": "TaDeMTL", "sinapov": "Sinapov et al.",
          "descriptor_ridge": "descriptor ridge", "lqr": "LQR (model-based)"}
# One run: Figure 1's caption, multi-task solid, lifelong dashed, single-task
# dotted. Several runs: the line style (and marker) tells the runs apart.
TICK_LABELS = {"sinapov": "Sinapov", "lqr": "LQR", "alpha": r"$\alpha^{(t)}$", "descriptor_ridge": "ridge"}  # under a method's point
LINESTYLES = {"pg": ":", "pg_ella": "--", "tadell": "--", "go_mtl": "-", "tademtl": "-",
              "sinapov": "-.", "descriptor_ridge": (0, (3, 1, 1, 1))}
RUN_LINESTYLES = ["-", "--", ":", "-.", (0, (5, 1, 1, 1, 1, 1)), (0, (1, 3))]
RUN_MARKERS = ["o", "s", "^", "D", "v", "P", "X", "*"]
METHOD_ORDER = ["pg", "alpha", "pg_ella", "tadell", "go_mtl", "tademtl", "sinapov", "descriptor_ridge", "lqr"]
# Panel titles; a domain not named here is titled by its name. The order of
# the panels is io.domain_rank.
DOMAIN_TITLES = {"sm": "Spring-mass-damper", "cartpole": "Cart-pole", "bicycle": "Bicycle",
                 "quadrotor": "Quadrotor"}
THETA_INIT = r"$\theta_{\mathrm{init}}$"

REWARD = r"average reward per step ($-\|x\| - c_u\|a\|$)"
ZS_REWARD = "zero-shot average reward per step"
JUMPSTART = "zero-shot jumpstart over %s\n(average reward per step)" % THETA_INIT
ITERATIONS = "policy-gradient iterations"
DPI = 110
FORMATS = ("png", "pdf", "svg")

# Drawing order: the grid, then the reference levels (theta_init, LQR, zero),
# then bands, error bars and the data on top.
Z_REFERENCE = 1.0
Z_BAND = 1.5
Z_INTERVAL = 2.0
Z_DATA = 2.5

CI, SE = "ci", "se"  # the interval to draw where summary.json holds both


def colour(m: str) -> str:
    if m in COLOURS:
        return COLOURS[m]
    return FALLBACK_COLOURS[zlib.crc32(m.encode()) % len(FALLBACK_COLOURS)]


def label(m: str) -> str:
    return LABELS.get(m, m)


def method_key(m: str) -> tuple[int, str]:
    return (METHOD_ORDER.index(m) if m in METHOD_ORDER else len(METHOD_ORDER), m)


# ---------------------------------------------------------------------------
# What is drawn: a mean with the interval to draw around it, as summary.json
# gives them.


def ci_text(level: float) -> str:
    return "%g%% bootstrap interval of the mean" % (100.0 * level)


SE_TEXT = "mean ± 1 s.e."


@dataclass(frozen=True)
class Estimate:
    """A mean over `n` trials and the interval [lo, hi] drawn around it,
    `kind` saying what the interval is (ci_text() or SE_TEXT); lo, hi and
    kind are None when no interval is drawn (n < 2, or none stored)."""
    mean: float
    n: int
    lo: Optional[float] = None
    hi: Optional[float] = None
    kind: Optional[str] = None


def _finite(*xs: float) -> bool:
    return all(x is not None and math.isfinite(x) for x in xs)


def estimate(cell: Cell, interval: str = CI, level: float = 0.95) -> Estimate:
    """The cell's mean and interval: its bootstrap `ci` when it has one and
    `interval` is CI, else mean ± se; none with fewer than 2 trials."""
    if cell.n < 2:
        return Estimate(cell.mean, cell.n)
    if interval == CI and _finite(*cell.ci):
        return Estimate(cell.mean, cell.n, cell.ci[0], cell.ci[1], ci_text(level))
    if _finite(cell.se):
        return Estimate(cell.mean, cell.n, cell.mean - cell.se, cell.mean + cell.se, SE_TEXT)
    return Estimate(cell.mean, cell.n)


@dataclass(frozen=True)
class Series:
    """Means at the x values (iterations, numbers of tasks) with the interval
    [lo, hi] at each (None when none is drawn), over n trials."""
    x: list[float]
    mean: list[float]
    n: int
    lo: Optional[list[float]] = None
    hi: Optional[list[float]] = None
    kind: Optional[str] = None


def curve_series(c: Curve, interval: str = CI, level: float = 0.95) -> Series:
    """A curve of summary.json at iterations 0..N: the band is its ci_lo..ci_hi
    (or mean ± se), none with fewer than 2 trials."""
    x = list(range(len(c.mean)))
    n = c.first.n
    if n >= 2:
        if interval == CI and _finite(*c.ci_lo, *c.ci_hi):
            return Series(x, c.mean, n, c.ci_lo, c.ci_hi, ci_text(level))
        if _finite(*c.se):
            return Series(x, c.mean, n, [m - s for m, s in zip(c.mean, c.se)],
                          [m + s for m, s in zip(c.mean, c.se)], SE_TEXT)
    return Series(x, c.mean, n)


def estimates_series(xs: Sequence[float], es: Sequence[Estimate]) -> Series:
    """Estimates at x values as one series; its interval only where every
    point has one of one kind."""
    kinds = {e.kind for e in es}
    n = min(e.n for e in es)
    if len(kinds) == 1 and None not in kinds:
        return Series(list(xs), [e.mean for e in es], n, [e.lo for e in es], [e.hi for e in es], kinds.pop())
    return Series(list(xs), [e.mean for e in es], n)


# ---------------------------------------------------------------------------
# What the figures of one run draw, each None when the run lacks it.


@dataclass(frozen=True)
class StudyData:
    """An appendix study: method -> variant -> zero-shot estimate (reward or
    jumpstart), and theta_init's level to draw beside it (None when the
    statistic is the jumpstart, whose theta_init level is 0)."""
    stats: dict[str, dict[str, Estimate]]
    theta_init: Optional[Estimate]


@dataclass(frozen=True)
class PolicyData:
    """Two policy parameters (cols, their 0-based indices among the n_params
    of policies.csv) of every policy, per (method, split), over `trials`."""
    cols: tuple[str, str]
    index: tuple[int, int]
    n_params: int
    trials: int
    pts: dict[tuple[str, str], np.ndarray]


ParamSpec = Tuple[Union[int, str], Union[int, str]]  # --params: indices or column names
DEFAULT_PARAMS: ParamSpec = (0, 1)


@dataclass(frozen=True)
class RunData:
    directory: str
    basename: str
    name: str
    domain: str
    title: str
    trials: int
    learning: Optional[dict[str, Series]]
    warm_start: Optional[dict[str, Series]]
    zero_shot: Optional[dict[str, Estimate]]  # jumpstart over theta_init, every method but pg
    runtime: Optional[dict[str, Series]]      # seconds per task against the number of tasks
    feature_subsets: Optional[StudyData]      # jumpstart
    train_tasks: Optional[StudyData]          # reward, with theta_init's
    policies: Optional[PolicyData]
    warnings: tuple[str, ...] = ()            # what was asked for and not drawn (--params)

    def order(self) -> tuple[int, str]:
        return (domain_rank(self.domain), self.basename)


def phase_data(run: RunDir, phase: str, interval: str, level: float) -> Optional[dict[str, Series]]:
    """Method -> curve of the phase; None unless a method other than lqr has one."""
    d = run.summary.phase(phase)
    if not any(m != "lqr" for m in d):
        return None
    return {m: curve_series(c, interval, level) for m, c in d.items()}


def study_data(run: RunDir, study: str, statistic: str, interval: str, level: float,
               theta_init: bool) -> Optional[StudyData]:
    by_variant = run.summary.study(study, statistic)
    if not by_variant:
        return None
    stats: dict[str, dict[str, Estimate]] = {}
    for variant, methods in by_variant.items():
        for method, cell in methods.items():
            stats.setdefault(method, {})[variant] = estimate(cell, interval, level)
    level_cell = run.summary.zero_shot("reward").get("pg") if theta_init else None
    return StudyData(stats, estimate(level_cell, interval, level) if level_cell else None)


def runtime_data(rt: Optional[Runtime]) -> Optional[dict[str, Series]]:
    """meta.json's runtime summary holds means and s.e. (no bootstrap interval)."""
    if not rt:
        return None
    out = {}
    for m, by_n in rt.per_task.items():
        ns = sorted(by_n)
        out[m] = estimates_series(ns, [estimate(by_n[n], SE) for n in ns])
    return out


def resolve_params(cols: Sequence[str], params: ParamSpec) -> tuple[Optional[tuple[int, int]], str]:
    """The 0-based indices of --params among the policy columns, or (None, why not)."""
    idx = []
    for p in params:
        if isinstance(p, int):
            if not 0 <= p < len(cols):
                return None, "has %d policy parameters (indices 0-%d), not %d" % (len(cols), len(cols) - 1, p)
            idx.append(p)
        elif p in cols:
            idx.append(cols.index(p))
        else:
            some = cols if len(cols) <= 6 else cols[:4] + ["... (%d in all)" % len(cols)]
            return None, "has no policy parameter %s (it has %s)" % (p, ", ".join(some))
    return (idx[0], idx[1]), ""


def policies_data(run: RunDir, params: ParamSpec = DEFAULT_PARAMS) -> tuple[Optional[PolicyData], str]:
    """policies.csv's points in the two parameters; (None, why) when the run
    has no policies or not those parameters."""
    rows = run.rows("policies")
    if not rows:
        return None, ""
    # The policy entries only: policies.csv also ends with spectral_radius
    # (and a run's other non-theta columns are no policy parameter).
    cols = [c for c in rows[0] if c.startswith("theta_")]
    if len(cols) < 2:
        return None, ""
    index, why = resolve_params(cols, params)
    if index is None:
        return None, "%s %s: its policy figure is not drawn" % (run.directory, why)
    i, j = index
    pts: dict[tuple[str, str], list[tuple[float, float]]] = {}
    for r in rows:
        pts.setdefault((r["method"], r["split"]), []).append((float(r[cols[i]]), float(r[cols[j]])))
    return PolicyData((cols[i], cols[j]), (i, j), len(cols), run.summary.trials,
                      {k: np.array(v) for k, v in pts.items()}), ""


def run_data(run: RunDir, params: ParamSpec = DEFAULT_PARAMS, interval: str = CI) -> RunData:
    """What the figures of one run draw; `params` picks Figure 7's two policy
    parameters, `interval` the interval where summary.json has both (CI or SE)."""
    level = run.summary.bootstrap_level
    zero_shot = {m: estimate(c, interval, level) for m, c in run.summary.zero_shot("jumpstart").items() if m != "pg"}
    policies, why = policies_data(run, params)
    return RunData(run.directory, run.basename, run.name, run.domain,
                   DOMAIN_TITLES.get(run.domain, run.domain or run.name), run.summary.trials,
                   phase_data(run, "learning", interval, level), phase_data(run, "warm_start", interval, level),
                   zero_shot or None, runtime_data(run.runtime),
                   study_data(run, "feature_subsets", "jumpstart", interval, level, theta_init=False),
                   study_data(run, "train_tasks", "reward", interval, level, theta_init=True),
                   policies, (why,) if why else ())


def feature_order(variants: Sequence[str]) -> list[str]:
    """Subsets by size, then by the order of the features in the largest subset (m, d, k)."""
    full = max((v.split("+") for v in variants), key=len)
    rank = {f: i for i, f in enumerate(full)}
    return sorted(variants, key=lambda v: (len(v.split("+")), [rank.get(f, len(rank)) for f in v.split("+")], v))


def number(s: str) -> Union[int, float]:
    """A variant of the train_tasks study (a number of tasks) as a number."""
    f = float(s)
    return int(f) if f.is_integer() else f


# ---------------------------------------------------------------------------
# Several runs in one figure.


@dataclass(frozen=True)
class Source:
    """Which directory of plot.py's command line a run came from: `label`
    names it in legends and gids (empty when there is one directory),
    `index` picks its line style and marker."""
    label: str = ""
    index: int = 0

    @property
    def linestyle(self):
        return RUN_LINESTYLES[self.index % len(RUN_LINESTYLES)]

    @property
    def marker(self) -> str:
        return RUN_MARKERS[self.index % len(RUN_MARKERS)]

    def gid(self, name: str) -> str:
        return "%s:%s" % (self.label, name) if self.label else name


ONE = Source()


@dataclass(frozen=True)
class Group:
    """The runs drawn together: one run, or the runs of one name (e.g. sm)
    from several directories, overlaid and told apart by their Source."""
    members: tuple[tuple[Source, RunData], ...]

    @staticmethod
    def of(x: Union[RunData, "Group"]) -> "Group":
        return x if isinstance(x, Group) else Group(((ONE, x),))

    @property
    def first(self) -> RunData:
        return self.members[0][1]

    @property
    def basename(self) -> str:
        return self.first.basename

    @property
    def domain(self) -> str:
        return self.first.domain

    @property
    def title(self) -> str:
        titles = []
        for _, r in self.members:
            if r.title not in titles:
                titles.append(r.title)
        return " / ".join(titles)

    @property
    def overlaid(self) -> bool:
        return len(self.members) > 1

    def order(self) -> tuple[int, str]:
        return self.first.order()

    def items(self, attr: str) -> list[tuple[Source, object]]:
        """(source, data) of every member that has this figure's data."""
        return [(s, getattr(r, attr)) for s, r in self.members if getattr(r, attr)]


# ---------------------------------------------------------------------------
# Drawing on one axes. Each draw function takes [(Source, data)] and returns
# what it drew (Drawn): the legend's entries, the trials and intervals, from
# which the figure's statement of n and of its intervals is written.


@dataclass
class Drawn:
    mark: Optional[str]  # what shows the intervals: "shaded", "error bars"; None: no statistic
    entries: dict[str, tuple[tuple, object, str]] = field(default_factory=dict)  # key -> (order, handle, label)
    trials: dict[str, set[int]] = field(default_factory=dict)  # source label -> numbers of trials drawn
    kinds: set[str] = field(default_factory=set)  # the intervals drawn
    without: bool = False  # something of fewer than 2 trials, drawn without an interval

    def method(self, m: str, handle: object) -> None:
        self.entries.setdefault("m:" + m, ((0,) + method_key(m), handle, label(m)))

    def reference(self, key: str, handle: object, text: str) -> None:
        # in the order drawn
        self.entries.setdefault("r:" + key, ((1, sum(k.startswith("r:") for k in self.entries), key), handle, text))

    def source(self, src: Source, handle: object) -> None:
        if src.label:
            self.entries.setdefault("s:" + src.label, ((2, src.index, src.label), handle, src.label))

    def saw(self, src: Source, n: int, kind: Optional[str]) -> None:
        self.trials.setdefault(src.label, set()).add(n)
        if kind:
            self.kinds.add(kind)
        elif self.mark and n < 2:
            self.without = True

    def handles(self) -> list[tuple[object, str]]:
        return [(h, t) for _, h, t in sorted(self.entries.values(), key=lambda e: e[0])]

    def merge(self, other: "Drawn") -> None:
        for k, v in other.entries.items():
            self.entries.setdefault(k, v)
        for k, v in other.trials.items():
            self.trials.setdefault(k, set()).update(v)
        self.kinds |= other.kinds
        self.without |= other.without


def _trials_text(ns: set[int]) -> str:
    return "%s trial%s" % ("/".join(str(n) for n in sorted(ns)), "" if ns == {1} else "s")


def note_parts(d: Drawn) -> tuple[str, str]:
    """(what the points are, over how many trials; what the intervals are)."""
    if not d.trials:
        return "", ""
    per_source = {k: frozenset(v) for k, v in d.trials.items()}
    if len(set(per_source.values())) == 1:
        ns = set(next(iter(per_source.values())))
        n = _trials_text(ns)
    else:
        ns = {n for v in per_source.values() for n in v}
        n = ", ".join("%s (%s)" % (_trials_text(set(v)), k) for k, v in per_source.items())
    if d.mark is None:
        return "every learned policy of %s" % n, ""
    what = n if ns == {1} else "mean over %s" % n
    if not d.kinds:
        return what, "no interval (fewer than 2 trials)" if d.without else ""
    parts = ["%s: %s" % (d.mark, ", ".join(sorted(d.kinds)))]
    if d.without:
        parts.append("none with fewer than 2 trials")
    return what, "; ".join(parts)


def _join(parts: Sequence[str], width: int = 75) -> str:
    """The parts of a note on one line, or one a line when that is too long."""
    parts = [p for p in parts if p]
    one = "; ".join(parts)
    return one if len(one) <= width else "\n".join(parts)


def note(d: Drawn) -> str:
    return _join(note_parts(d))


def _proxy(m: str, marker: Optional[str] = None) -> Line2D:
    """A method's legend entry when the line style or marker belongs to the runs."""
    if marker:
        return Line2D([], [], color=colour(m), marker=marker, linestyle="", markersize=5)
    return Line2D([], [], color=colour(m), linestyle="-", linewidth=1.6)


def _source_proxy(src: Source, line: bool, marker: bool) -> Line2D:
    return Line2D([], [], color="0.3", linestyle=src.linestyle if line else "",
                  marker=src.marker if marker else None, markersize=5, linewidth=1.4)


def draw_curves(ax: Axes, items: Sequence[tuple[Source, dict[str, Series]]]) -> Drawn:
    d = Drawn("shaded")
    multi = any(s.label for s, _ in items)
    last = 0
    for src, data in items:
        for method in sorted(data, key=method_key):
            c = data[method]
            if method == "lqr":
                # a fixed controller: its one measurement, at iteration 0, as a level
                h = ax.axhline(c.mean[0], color=colour("lqr"), linestyle=src.linestyle if multi else "--",
                               linewidth=1.1, zorder=Z_REFERENCE, gid=src.gid("lqr"))
                d.reference("lqr", _proxy("lqr") if multi else h, label("lqr"))
                d.source(src, _source_proxy(src, True, False))
                continue
            ls = src.linestyle if multi else LINESTYLES.get(method, "-")
            h, = ax.plot(c.x, c.mean, color=colour(method), linestyle=ls, linewidth=1.6, zorder=Z_DATA,
                         gid=src.gid(method))
            if c.lo is not None:
                ax.fill_between(c.x, c.lo, c.hi, color=colour(method), alpha=0.10 if multi else 0.18,
                                linewidth=0, zorder=Z_BAND, gid=src.gid(method) + "/band")
            d.saw(src, c.n, c.kind)
            d.method(method, _proxy(method) if multi else h)
            d.source(src, _source_proxy(src, True, False))
            last = max(last, c.x[-1])
    # the data's range, in whole iterations
    ax.set_xlim(0, max(last, 1))
    ax.xaxis.set_major_locator(ticker.MaxNLocator(integer=True, steps=[1, 2, 5, 10]))
    ax.set_xlabel(ITERATIONS)
    ax.set_ylabel(REWARD)
    _grid(ax)
    return d


def _grid(ax: Axes, axis: str = "both", which: str = "major") -> None:
    ax.set_axisbelow(True)
    ax.grid(alpha=0.3, axis=axis, which=which)


def _errorbars(ax: Axes, xs: Sequence[float], lo: Sequence[float], hi: Sequence[float], c: str, gid: str) -> None:
    """Error bars from lo to hi (summary.json's interval, its numbers exactly:
    a vertical segment and two caps), beneath the points."""
    ax.vlines(xs, lo, hi, colors=c, linewidth=1.0, zorder=Z_INTERVAL, gid=gid + "/interval")
    for ends in (lo, hi):
        ax.plot(xs, ends, linestyle="none", marker="_", markersize=6, markeredgewidth=1.0, color=c,
                zorder=Z_INTERVAL, gid=gid + "/interval")


Stat = Callable[[str, str], Optional[Estimate]]  # (category, method) -> its estimate, if any


def draw_points(ax: Axes, categories: Sequence[str], cells: Sequence[tuple[Source, Stat]],
                methods: Sequence[str], width: float = 0.7) -> Drawn:
    """A point with its interval per (category, method, source) that has an
    estimate, side by side within each category (at x = its index); one
    Line2D per (source, method), with that gid, holds its points."""
    d = Drawn("error bars")
    multi = any(s.label for s, _ in cells)
    pts: dict[tuple[int, str], list[tuple[float, Estimate]]] = {}
    for i, cat in enumerate(categories):
        slots = [(m, k) for m in methods for k, (_, stat) in enumerate(cells) if stat(cat, m) is not None]
        w = width / max(len(slots), 1)
        for s, (m, k) in enumerate(slots):
            x = i - width / 2 + (s + 0.5) * w if len(slots) > 1 else float(i)
            pts.setdefault((k, m), []).append((x, cells[k][1](cat, m)))
    for (k, m), p in sorted(pts.items(), key=lambda kv: (method_key(kv[0][1]), kv[0][0])):
        src = cells[k][0]
        xs = [x for x, _ in p]
        es = [e for _, e in p]
        marker = src.marker if multi else "o"
        h, = ax.plot(xs, [e.mean for e in es], linestyle="none", marker=marker, markersize=6, color=colour(m),
                     markeredgecolor="white", markeredgewidth=0.6, zorder=Z_DATA, gid=src.gid(m))
        with_interval = [(x, e) for x, e in p if e.kind]
        if with_interval:
            _errorbars(ax, [x for x, _ in with_interval], [e.lo for _, e in with_interval],
                       [e.hi for _, e in with_interval], colour(m), src.gid(m))
        for e in es:
            d.saw(src, e.n, e.kind)
        d.method(m, _proxy(m, "o") if multi else h)
        d.source(src, _source_proxy(src, False, True))
    ax.set_xticks(range(len(categories)))
    ax.set_xlim(-0.5, len(categories) - 0.5)
    _grid(ax, axis="y")
    return d


def draw_zero_level(ax: Axes, d: Drawn) -> None:
    """The jumpstart of theta_init itself: 0, beneath the points."""
    h = ax.axhline(0, color=colour("pg"), linestyle=":", linewidth=1.2, zorder=Z_REFERENCE, gid="theta_init")
    d.reference("theta_init", h, "%s (jumpstart 0)" % THETA_INIT)


def draw_zero_shot(ax: Axes, items: Sequence[tuple[Source, dict[str, Estimate]]]) -> Drawn:
    """Figure 3a of one domain: the jumpstart of each method (x: the methods)."""
    methods = sorted({m for _, data in items for m in data}, key=method_key)
    cells = [(src, (lambda data: lambda cat, m: data.get(m) if cat == m else None)(data)) for src, data in items]
    d = draw_points(ax, methods, cells, methods)
    ax.set_xticklabels([TICK_LABELS.get(m, label(m)) for m in methods], fontsize=8)
    draw_zero_level(ax, d)
    ax.set_ylabel(JUMPSTART)
    # the x labels name the methods: the legend keeps only the references and runs
    d.entries = {k: v for k, v in d.entries.items() if not k.startswith("m:")}
    return d


def draw_feature_subsets(ax: Axes, items: Sequence[tuple[Source, StudyData]]) -> Drawn:
    """Figure 5: the jumpstart with each subset of the descriptor features."""
    variants = feature_order(sorted({v for _, data in items for by_v in data.stats.values() for v in by_v}))
    methods = sorted({m for _, data in items for m in data.stats}, key=method_key)
    cells = [(src, (lambda st: lambda cat, m: st.get(m, {}).get(cat))(data.stats)) for src, data in items]
    d = draw_points(ax, variants, cells, methods)
    ax.set_xticklabels(["{%s}" % v.replace("+", ", ") for v in variants], fontsize=8)
    ax.set_xlabel("descriptor features used")
    draw_zero_level(ax, d)
    ax.set_ylabel(JUMPSTART)
    return d


def draw_lines_at(ax: Axes, items: Sequence[tuple[Source, dict[str, Series]]], scale_by_x: bool = False,
                  method_styles: bool = True, dodge: float = 0.0) -> tuple[Drawn, list[float]]:
    """Means against a number (of tasks) with error bars, one line per
    (source, method); with scale_by_x each y is x times the mean (the runtime
    study's total from its per-task time). `dodge` (a fraction of the x
    range) sets the lines side by side, so that equal means keep their error
    bars apart; the ticks stay at the x values. Returns what it drew and the xs."""
    d = Drawn("error bars")
    multi = any(s.label for s, _ in items)
    xs_all = sorted({x for _, data in items for s in data.values() for x in s.x})
    slots = [(k, m) for k, (_, data) in enumerate(items) for m in sorted(data, key=method_key)]
    step = dodge * ((xs_all[-1] - xs_all[0]) if len(xs_all) > 1 else 1.0)
    for k_src, (src, data) in enumerate(items):
        for m in sorted(data, key=method_key):
            s = data[m]
            k = list(s.x) if scale_by_x else [1.0] * len(s.x)
            ys = [f * y for f, y in zip(k, s.mean)]
            dx = (slots.index((k_src, m)) - (len(slots) - 1) / 2) * step
            xs = [x + dx for x in s.x]
            ls = src.linestyle if multi else (LINESTYLES.get(m, "-") if method_styles else "-")
            h, = ax.plot(xs, ys, color=colour(m), linestyle=ls, marker=src.marker if multi else "o", markersize=4,
                         linewidth=1.4, zorder=Z_DATA, gid=src.gid(m))
            if s.lo is not None:
                _errorbars(ax, xs, [f * y for f, y in zip(k, s.lo)], [f * y for f, y in zip(k, s.hi)], colour(m),
                           src.gid(m))
            d.saw(src, s.n, s.kind)
            d.method(m, _proxy(m) if multi else h)
            d.source(src, _source_proxy(src, True, True))
    # ticks exactly at the data's x values
    ax.set_xticks(xs_all)
    ax.set_xticklabels(["%g" % x for x in xs_all])
    ax.xaxis.set_minor_locator(ticker.NullLocator())
    return d, xs_all


def draw_runtime(ax: Axes, items: Sequence[tuple[Source, dict[str, Series]]], total: bool = False) -> Drawn:
    """Per-task CPU time (of the unit's one thread), or with `total` the total:
    runtime.csv defines seconds_per_task = seconds_total / n_tasks, so the
    total's mean and s.e. are n times the per-task ones of meta.json."""
    d, _ = draw_lines_at(ax, items, scale_by_x=total, method_styles=False)
    ax.set_yscale("log")
    ax.yaxis.set_major_locator(ticker.LogLocator(subs=(1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(ticker.FuncFormatter(lambda y, _: "%g" % y))
    ax.yaxis.set_minor_formatter(ticker.NullFormatter())
    ax.set_xlabel("number of tasks")
    ax.set_ylabel("total CPU time (s, one thread)" if total else "CPU time per task (s, one thread)")
    _grid(ax, which="both")
    return d


def draw_train_tasks(ax: Axes, items: Sequence[tuple[Source, StudyData]]) -> Drawn:
    """Figure 6: the zero-shot reward against the number of training tasks."""
    series = []
    for src, data in items:
        by_m = {}
        for m, by_n in data.stats.items():
            ns = sorted(by_n, key=float)
            by_m[m] = estimates_series([number(n) for n in ns], [by_n[n] for n in ns])
        series.append((src, by_m))
    d, _ = draw_lines_at(ax, series, dodge=0.012)
    multi = any(s.label for s, _ in items)
    for src, data in items:
        if data.theta_init is not None:
            h = ax.axhline(data.theta_init.mean, color=colour("pg"), linestyle=src.linestyle if multi else ":",
                           linewidth=1.4, zorder=Z_REFERENCE, gid=src.gid("theta_init"))
            d.reference("theta_init", Line2D([], [], color=colour("pg"), linestyle="-", linewidth=1.4) if multi
                        else h, "%s (no training)" % THETA_INIT)
    ax.set_xlabel("number of training tasks")
    ax.set_ylabel(ZS_REWARD)
    _grid(ax)
    return d


def draw_policies(ax: Axes, items: Sequence[tuple[Source, PolicyData]]) -> Drawn:
    """Figure 7: every policy as a point in two of its parameters; training
    tasks dots (single-task PG's alpha rings), test tasks crosses; translucent,
    so that dense clouds show their density."""
    d = Drawn(None)
    for src, data in items:
        pts = data.pts
        n = sum(len(p) for p in pts.values())
        k = max(0.35, min(1.0, math.sqrt(300.0 / max(n, 1))))  # smaller markers when there are many
        for m in sorted({m for m, _ in pts}, key=method_key):
            c = colour(m)
            if (m, "train") in pts:
                p = pts[(m, "train")]
                if m == "alpha":  # L s(t) sits on alpha(t) when the dictionary fits: a ring shows both
                    ax.scatter(p[:, 0], p[:, 1], s=46 * k, facecolors="none", edgecolors=c, linewidths=1.1 * k,
                               alpha=0.6, zorder=2, gid=src.gid(m) + "/train", rasterized=True)
                else:
                    ax.scatter(p[:, 0], p[:, 1], s=13 * k, color=c, alpha=0.45, linewidths=0, zorder=3,
                               gid=src.gid(m) + "/train", rasterized=True)
            if (m, "test") in pts:
                p = pts[(m, "test")]
                ax.scatter(p[:, 0], p[:, 1], s=30 * k, color=c, marker="x", linewidths=1.2 * k, alpha=0.55,
                           zorder=4, gid=src.gid(m) + "/test", rasterized=True)
            d.method(m, Line2D([], [], color=c, marker="s", linestyle="", markersize=6))
        d.reference("train", Line2D([], [], color="grey", marker="o", linestyle="", markersize=4), "training tasks")
        d.reference("test", Line2D([], [], color="grey", marker="x", linestyle="", markersize=6),
                    "test tasks (zero-shot)")
        d.saw(src, data.trials, None)
        (i, j), (a, b), n_params = data.index, data.cols, data.n_params
        ax.set_xlabel("%s (index %d of %d parameters)" % (a, i, n_params))
        ax.set_ylabel("%s (index %d)" % (b, j))
    _grid(ax)
    return d


# ---------------------------------------------------------------------------
# Figures.


def save(fig: Figure, path: str) -> None:
    """Writes the figure in the format of the path's extension (png, pdf,
    svg). PNG at DPI, reduced to a 256-colour palette when Pillow is there
    (a scatter of thousands of anti-aliased points is then ~3x smaller); PDF
    and SVG without a creation date, so that the same data gives the same
    file."""
    fmt = os.path.splitext(path)[1].lstrip(".").lower()
    if fmt not in FORMATS:
        raise ValueError("%s: the format must be one of %s" % (path, ", ".join(FORMATS)))
    if fmt != "png":
        meta = {"CreationDate": None} if fmt == "pdf" else {"Date": None}
        fig.savefig(path, format=fmt, dpi=DPI, bbox_inches="tight", metadata=meta)
        return
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=DPI, bbox_inches="tight")
    try:
        from PIL import Image
        Image.open(io.BytesIO(buf.getvalue())).convert("RGB").quantize(256, method=2).save(path, optimize=True)
    except ImportError:
        with open(path, "wb") as f:
            f.write(buf.getvalue())


def _title(main: str, *notes: str) -> str:
    return "\n".join([main] + [n for n in notes if n])


def single_figure(draw: Callable[[Axes, Sequence], Drawn], items: Sequence, title: str,
                  figsize: tuple[float, float] = (6.4, 4.0)) -> Optional[Figure]:
    """One axes; its title states n and the intervals (from what was drawn)."""
    if not items:
        return None
    fig = Figure(figsize=figsize)
    ax = fig.subplots()
    d = draw(ax, items)
    ax.set_title(_title(title, note(d)), fontsize=10)
    handles = d.handles()
    if handles:
        ax.legend(*zip(*handles), fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    return fig


def panel_figure(panels: Sequence[tuple[str, Sequence]],
                 draw: Union[Callable[[Axes, Sequence], Drawn], Sequence[Callable[[Axes, Sequence], Drawn]]],
                 suptitle: str,
                 panel_size: tuple[float, float] = (4.4, 3.3), ncols: Optional[int] = None,
                 share: bool = False) -> Optional[Figure]:
    """panels: [(panel title, items)], one axes each (its own y scale unless
    `share`), drawn by `draw` (or by the panel's own of a list of them), one
    legend below them all. The number of trials and the kind of
    interval go into the suptitle when every panel has the same, else into
    each panel's title."""
    draws = list(draw) if isinstance(draw, (list, tuple)) else [draw] * len(panels)
    kept = [(t, it, f) for (t, it), f in zip(panels, draws) if it]
    if not kept:
        return None
    n = len(kept)
    ncols = ncols or (2 if n == 4 else min(n, 3))
    nrows = math.ceil(n / ncols)
    fig = Figure(figsize=(panel_size[0] * ncols, panel_size[1] * nrows + 0.7))
    axes = fig.subplots(nrows, ncols, squeeze=False, sharex=share, sharey=share)
    drawn = []
    for ax, (title, items, f) in zip(axes.flat, kept):
        drawn.append(f(ax, items))
        ax.set_title(title, fontsize=10)
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    shown = list(axes.flat)[:n]
    if len({ax.get_ylabel() for ax in shown}) == 1:  # one y label per row, left
        for k, ax in enumerate(shown):
            if k % ncols:
                ax.set_ylabel("")
    parts = [note_parts(d) for d in drawn]
    common = []
    for k in (0, 1):
        if len({p[k] for p in parts}) == 1:
            common.append(parts[0][k])
        else:
            for ax, p in zip(axes.flat, parts):
                ax.set_title(_title(ax.get_title(), p[k]), fontsize=10)
    fig.suptitle(_title(suptitle, _join(common, 90)), fontsize=12)
    fig.tight_layout()
    merged = Drawn(None)
    for d in drawn:
        merged.merge(d)
    handles = merged.handles()
    if handles:
        fig.legend(*zip(*handles), loc="upper center", bbox_to_anchor=(0.5, 0.0),
                   ncol=len(handles) if len(handles) <= 7 else math.ceil(len(handles) / 2), fontsize=8,
                   frameon=False)
    return fig


def policies_figure(group: Group, title: str) -> Optional[Figure]:
    """One run's policies, or one panel per run (same axes) when several."""
    items = group.items("policies")
    if len(items) <= 1:
        return single_figure(draw_policies, items, title, figsize=(5.6, 4.4))
    return panel_figure([(src.label, [(src, data)]) for src, data in items], draw_policies, title,
                        panel_size=(4.4, 3.6), share=True)


def _pair(group_or_data: object) -> str:
    cols = [r.policies.cols for _, r in group_or_data.members if r.policies]
    return " vs ".join(cols[0]) if cols and len(set(cols)) == 1 else "two parameters"


def run_figures(run: Union[RunData, Group]) -> Iterator[tuple[str, Figure]]:
    """(file stem, figure) of every figure of one run (or of one group of
    runs, overlaid) that has data."""
    g = Group.of(run)
    t = g.title
    figures = [
        ("learning", lambda: single_figure(draw_curves, g.items("learning"),
                                           "%s: learning curves (training tasks)" % t)),
        ("warm_start", lambda: single_figure(draw_curves, g.items("warm_start"), "%s: warm starts (test tasks)" % t)),
        ("zero_shot", lambda: single_figure(draw_zero_shot, g.items("zero_shot"),
                                            "%s: zero-shot transfer (test tasks)" % t, figsize=(5.2, 4.0))),
        ("runtime", lambda: single_figure(draw_runtime, g.items("runtime"), "%s: runtime" % t, figsize=(5.2, 4.0))),
        ("feature_subsets", lambda: single_figure(draw_feature_subsets, g.items("feature_subsets"),
                                                  "%s: zero-shot jumpstart by descriptor features" % t)),
        ("train_tasks", lambda: single_figure(draw_train_tasks, g.items("train_tasks"),
                                              "%s: zero-shot reward by number of training tasks" % t)),
        ("policies", lambda: policies_figure(g, "%s: learned policies (%s)" % (t, _pair(g)))),
    ]
    for stem, make in figures:  # one figure alive at a time
        fig = make()
        if fig is not None:
            yield stem, fig


def runtime_figure(groups: Sequence[Group]) -> Optional[Figure]:
    """Figure 2 from the group with the most task counts (the dedicated runtime study)."""
    timed = [g for g in groups if g.items("runtime")]
    if not timed:
        return None
    g = max(timed, key=lambda g: (max(len({x for s in data.values() for x in s.x}) for _, data in g.items("runtime")),
                                  g.first.name == "runtime"))
    items = g.items("runtime")
    return panel_figure([("per task", items), ("total (n × the per-task mean)", items)],
                        [draw_runtime, lambda ax, it: draw_runtime(ax, it, total=True)],
                        "Figure 2: runtime (%s, run %s)" % (g.title, g.first.name), panel_size=(4.5, 3.4), ncols=2)


def paper_figures(runs: Sequence[Union[RunData, Group]]) -> Iterator[tuple[str, Figure]]:
    """(file stem, figure) of the paper's figures, one panel per domain (runs
    or groups sorted by their order), each panel with its own y scale."""
    groups = [Group.of(r) for r in runs]

    def panels(attr: str, keep: Callable[[Group], bool] = lambda g: True) -> list[tuple[str, list]]:
        """(title, items) of every group that has this figure's data; a domain
        that has several such groups names the run too."""
        gs = [g for g in groups if keep(g) and g.items(attr)]
        titles = [g.title for g in gs]
        return [(g.title if titles.count(g.title) == 1 else "%s (%s)" % (g.title, g.first.name), g.items(attr))
                for g in gs]

    def policy_panels() -> list[tuple[str, list]]:
        """Figure 7: a panel per domain, and per run when several are overlaid
        (points of several runs in one scatter would hide each other)."""
        out = []
        for title, items in panels("policies"):
            if len(items) == 1:
                out.append((title, items))
            else:
                out += [("%s: %s" % (title, src.label), [(src, data)]) for src, data in items]
        return out

    def pair_text() -> str:
        pairs = {r.policies.index for g in groups for _, r in g.members if r.policies}
        if len(pairs) == 1:
            i, j = pairs.pop()
            return "parameters %d and %d" % (i, j) if (i, j) != (0, 1) else "first two parameters"
        return "two parameters"

    n_sources = max(len(g.members) for g in groups) if groups else 1
    figures = [
        ("fig1_learning", lambda: panel_figure(panels("learning"), draw_curves,
                                               "Figure 1: learning curves on the training tasks")),
        ("fig2_runtime", lambda: runtime_figure(groups)),
        ("fig3a_zero_shot", lambda: panel_figure(panels("zero_shot"), draw_zero_shot,
                                                 "Figure 3a: zero-shot jumpstart on the test tasks",
                                                 panel_size=(3.6, 3.4), ncols=4 if len(panels("zero_shot")) >= 4
                                                 else None)),
        ("fig3_warm_start", lambda: panel_figure(panels("warm_start", lambda g: g.domain != "quadrotor"), draw_curves,
                                                 "Figure 3: warm starts from the zero-shot policies (test tasks)")),
        ("fig4_quadrotor_warm_start", lambda: panel_figure(
            panels("warm_start", lambda g: g.domain == "quadrotor"), draw_curves,
            "Figure 4: warm start learning on quadrotor control", panel_size=(6.4, 4.0))),
        ("fig5_feature_subsets", lambda: panel_figure(
            panels("feature_subsets"), draw_feature_subsets,
            "Figure 5: zero-shot jumpstart with subsets of the descriptor features", panel_size=(6.0, 3.6))),
        ("fig6_train_tasks", lambda: panel_figure(panels("train_tasks"), draw_train_tasks,
                                                  "Figure 6: zero-shot reward against the number of training tasks")),
        ("fig7_policies", lambda: panel_figure(policy_panels(), draw_policies,
                                               "Figure 7: learned policies (%s)" % pair_text(),
                                               panel_size=(4.4, 3.6), ncols=n_sources if n_sources > 1 else None)),
    ]
    for stem, make in figures:
        fig = make()
        if fig is not None:
            yield stem, fig
