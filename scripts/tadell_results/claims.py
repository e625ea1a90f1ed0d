"""The claim table of docs/reproduction.md (SPEC section 6).

Every number comes from the runs' summary.json (means, standard errors and
paired sign-flip tests across trials, computed once by the C++ summary) and
from meta.json's runtime summary, except the few statistics summary.json
does not hold, which statistics_summary_lacks computes from the CSVs.

A claim "holds" when the difference has the claimed sign and p < 0.05
("negligible" when it is below 1% of the compared quantity); "not shown"
when it has the claimed sign but p >= 0.05; "does not hold" when it has the
opposite sign (the criteria of the two "about as good / close" claims are
stated in their rows).

Pure Python 3 standard library.
"""
from __future__ import annotations

import itertools
import math
import os
from collections import defaultdict
from dataclasses import dataclass, field
from typing import Iterable, Optional, Sequence

from tadell_results.io import Cell, Comparison, RunDir

DOMAINS = ["sm", "cartpole", "bicycle", "quadrotor"]
ALPHA = 0.05
HEADER = ("| claim (SPEC 6) | figure | domain | ours (mean ± s.e. over trials; paired sign-flip test) | holds? |\n"
          "|---|---|---|---|---|\n")
BEGIN, END = "<!-- claims:begin -->\n", "<!-- claims:end -->"


@dataclass(frozen=True)
class ClaimRow:
    claim: str
    figure: str
    domain: str
    numbers: str
    holds: str


# ---------------------------------------------------------------------------
# Statistics summary.json lacks


@dataclass
class Unsummarised:
    """What statistics_summary_lacks computes (see its docstring)."""
    # (phase, method) -> s.e. across trials of the per-trial mean over iterations
    auc_se: dict[tuple[str, str], float] = field(default_factory=dict)
    # (study, method, variant a, variant b) -> paired test of a - b, both orders
    study_pairs: dict[tuple[str, str, str, str], Comparison] = field(default_factory=dict)
    # zero-shot method -> paired test of its zero-shot reward - warm_start pg's last iteration
    zero_shot_vs_pg_last: dict[str, Comparison] = field(default_factory=dict)
    # zero-shot method -> trials whose zero-shot reward is at least pg's last - 5% of |pg's last|
    zero_shot_within_5pct_of_pg_last: dict[str, int] = field(default_factory=dict)


def statistics_summary_lacks(run: RunDir) -> Unsummarised:
    """The statistics of the claim table that summary.json does not hold,
    computed from the run's curves.csv, zero_shot.csv and studies.csv:

      1. the standard error across trials of each phase and method's "auc"
         (per trial: the mean over iterations of the task-mean reward);
         summary.json holds the auc only inside paired differences, and the
         auc's mean is the mean of curve.mean, taken from summary.json;
      2. paired tests between the variants of an appendix study (studies.csv,
         same method): summary.json's `studies` holds each variant's mean and
         s.e. only;
      3. the paired test across phases of a zero-shot reward against the
         warm-start pg curve's last iteration (PG trained on the test task),
         and the number of trials where the zero-shot reward is within 5% of
         it: summary.json pairs methods within one phase only.

    The rules are those of lib/experiment/statistics.h and results.cc, so
    that the numbers equal what summary.json would hold: per-trial means
    summed left to right in row (iteration) order; ddof = 1; the exact
    two-sided sign-flip p-value, a pattern counting when |its mean| >=
    |mean| - 1e-12. It enumerates all 2^n patterns and so refuses n > 20
    trials (the C++ switches to a seeded Monte Carlo there).
    """
    out = Unsummarised()
    curves: dict[tuple[str, str], dict[int, dict[int, list[float]]]] = defaultdict(
        lambda: defaultdict(lambda: defaultdict(list)))
    for r in run.rows("curves") or []:
        curves[(r["phase"], r["method"])][int(r["trial"])][int(r["iteration"])].append(float(r["reward"]))

    def task_mean(v: Sequence[float]) -> float:
        return _sum(v) / len(v)

    def auc(key: tuple[str, str]) -> dict[int, float]:
        return {t: _sum(task_mean(by_i[i]) for i in sorted(by_i)) / len(by_i) for t, by_i in curves[key].items()}

    for key in curves:
        out.auc_se[key] = _mean_se([v for _, v in sorted(auc(key).items())])[1]

    studies: dict[tuple[str, str, str], dict[int, list[float]]] = defaultdict(lambda: defaultdict(list))
    for r in run.rows("studies") or []:
        studies[(r["study"], r["method"], r["variant"])][int(r["trial"])].append(float(r["reward"]))
    variants: dict[tuple[str, str], list[str]] = defaultdict(list)
    for study, method, variant in studies:
        variants[(study, method)].append(variant)
    for (study, method), vs in variants.items():
        for a, b in itertools.combinations(vs, 2):
            c = _paired(study, "reward", a, b, _trial_means(studies[(study, method, a)]),
                        _trial_means(studies[(study, method, b)]))
            out.study_pairs[(study, method, a, b)] = c
            out.study_pairs[(study, method, b, a)] = c.reversed()

    pg = ("warm_start", "pg")
    if pg in curves:
        last = {t: task_mean(by_i[max(by_i)]) for t, by_i in curves[pg].items()}
        zero_shot: dict[str, dict[int, list[float]]] = defaultdict(lambda: defaultdict(list))
        for r in run.rows("zero_shot") or []:
            zero_shot[r["method"]][int(r["trial"])].append(float(r["reward"]))
        for method, by_trial in zero_shot.items():
            z = _trial_means(by_trial)
            out.zero_shot_vs_pg_last[method] = _paired("zero_shot-warm_start", "reward-last", method, "pg", z, last)
            out.zero_shot_within_5pct_of_pg_last[method] = sum(
                1 for t in z if t in last and z[t] >= last[t] - 0.05 * abs(last[t]))
    return out


def _sum(xs: Iterable[float]) -> float:
    """Left to right from 0.0, as the C++ sums (Python 3.12's sum() of floats is compensated)."""
    s = 0.0
    for x in xs:
        s += x
    return s


def _trial_means(by_trial: dict[int, list[float]]) -> dict[int, float]:
    return {t: _sum(v) / len(v) for t, v in by_trial.items()}


def _mean_se(v: Sequence[float]) -> tuple[float, float]:
    n = len(v)
    if n == 0:
        return math.nan, math.nan
    m = _sum(v) / n
    if n < 2:
        return m, math.nan
    return m, math.sqrt(_sum((x - m) * (x - m) for x in v) / (n - 1)) / math.sqrt(n)


def _paired(phase: str, statistic: str, a: str, b: str, va: dict[int, float], vb: dict[int, float]) -> Comparison:
    """The paired test of a - b on the trials both have (ascending trial order)."""
    d = [va[t] - vb[t] for t in sorted(va) if t in vb]
    n = len(d)
    m, se = _mean_se(d)
    p = math.nan
    if n > 20:
        raise ValueError("statistics_summary_lacks: %d trials; the exact sign-flip test stops at 20" % n)
    if n > 0 and math.isfinite(m):
        thr = abs(m) - 1e-12
        count = 0
        for signs in itertools.product((1.0, -1.0), repeat=n):
            if thr <= 0 or abs(_sum(s * x for s, x in zip(signs, d)) / n) >= thr:
                count += 1
        p = count / 2 ** n
    return Comparison(phase, statistic, a, b, n, m, se, p, wins=sum(1 for x in d if x > 0),
                      losses=sum(1 for x in d if x < 0))


# ---------------------------------------------------------------------------
# The table


def fmt(c: Cell) -> str:
    return "%.3f ± %.3f" % (c.mean, c.se)


def fmt_p(p: float) -> str:
    return "p = %.3f" % p if p >= 0.001 else "p < 0.001"


def diff_text(c: Comparison) -> str:
    """A paired difference and its sign-flip p-value, as the table prints it."""
    text = ("%+.3f ± %.3f" % (c.mean, c.se)) if abs(c.mean) >= 0.001 else ("%+.1e ± %.1e" % (c.mean, c.se))
    return "%s (%s)" % (text, fmt_p(c.sign_flip_p))


def verdict(c: Comparison, ref: Optional[float] = None) -> str:
    """`ref`: the size of the compared quantity; a significant difference
    below 1% of it is reported as negligible."""
    diff, p = c.mean, c.sign_flip_p
    if diff > 0 and p < ALPHA:
        if ref is not None and abs(diff) < 0.01 * abs(ref):
            return "holds, but negligible (< 1%)"
        return "holds"
    if diff > 0:
        return "not shown"
    if diff < 0 and p < ALPHA:
        return "does not hold"
    return "does not hold (n.s.)"


class _Domain:
    """One domain's run: summary.json, and what it lacks (computed on first use)."""

    def __init__(self, run: RunDir):
        self.run = run
        self.summary = run.summary
        self._lacking: Optional[Unsummarised] = None

    @property
    def lacking(self) -> Unsummarised:
        if self._lacking is None:
            self._lacking = statistics_summary_lacks(self.run)
        return self._lacking

    def has(self, phase: str, method: str) -> bool:
        return self.summary.curve(phase, method) is not None

    def auc(self, phase: str, method: str) -> Cell:
        """Across trials, the per-trial mean over iterations of the task-mean
        reward: the mean of curve.mean; its s.e. from statistics_summary_lacks."""
        c = self.summary.curve(phase, method)
        return Cell(_sum(c.mean) / len(c.mean), self.lacking.auc_se[(phase, method)], c.first.n)

    def diff(self, phase: str, statistic: str, a: str, b: str) -> Comparison:
        c = self.summary.comparison(phase, statistic, a, b)
        if c is None:
            raise KeyError("summary.json of %s has no comparison %s %s %s - %s"
                           % (self.run.directory, phase, statistic, a, b))
        return c


def rows(results: str) -> list[ClaimRow]:
    runs = {d: _Domain(RunDir(os.path.join(results, d))) for d in DOMAINS
            if os.path.isdir(os.path.join(results, d))}
    out: list[ClaimRow] = []

    def add(claim: str, fig: str, domain: str, numbers: str, holds: str) -> None:
        out.append(ClaimRow(claim, fig, domain, numbers, holds))

    c1 = "TaDeLL's learning curve lies above PG-ELLA's, which lies above single-task PG"
    for d, run in runs.items():
        if not (run.has("learning", "tadell") and run.has("learning", "pg_ella") and run.has("learning", "pg")):
            continue
        t, e, p = run.auc("learning", "tadell"), run.auc("learning", "pg_ella"), run.auc("learning", "pg")
        d1, d2 = run.diff("learning", "auc", "tadell", "pg_ella"), run.diff("learning", "auc", "pg_ella", "pg")
        add(c1, "1", d, "mean reward over iterations 0-30: TaDeLL %s, PG-ELLA %s, PG %s; TaDeLL − PG-ELLA %s; "
            "PG-ELLA − PG %s" % (fmt(t), fmt(e), fmt(p), diff_text(d1), diff_text(d2)),
            "TaDeLL > PG-ELLA: %s; PG-ELLA > PG: %s" % (verdict(d1, e.mean), verdict(d2, p.mean)))

    c2 = "TaDeLL is close to TaDeMTL (except possibly cart-pole)"
    for d, run in runs.items():
        if not (run.has("learning", "tadell") and run.has("learning", "tademtl")):
            continue
        t, b = run.auc("learning", "tadell"), run.auc("learning", "tademtl")
        diff = run.diff("learning", "auc", "tadell", "tademtl")
        close = abs(diff.mean) <= 0.05 * abs(b.mean)
        add(c2, "1", d, "TaDeLL %s, TaDeMTL %s; TaDeLL − TaDeMTL %s" % (fmt(t), fmt(b), diff_text(diff)),
            ("holds" if close else "does not hold") + " (criterion: the difference is at most 5% of TaDeMTL's value)")

    c3 = "TaDeLL's zero-shot policies beat theta_init and Sinapov et al. (most clearly on cart-pole)"
    for d, run in runs.items():
        zs = run.summary.zero_shot("reward")
        if not ("tadell" in zs and "pg" in zs):
            continue
        # theta_init is zero-shot method pg
        t, p0 = zs["tadell"], zs["pg"]
        d1 = run.diff("zero_shot", "reward", "tadell", "pg")
        text = "zero-shot reward: TaDeLL %s, theta_init %s" % (fmt(t), fmt(p0))
        holds = "vs theta_init: %s" % verdict(d1, p0.mean)
        if "sinapov" in zs:
            d2 = run.diff("zero_shot", "reward", "tadell", "sinapov")
            text += ", Sinapov %s; TaDeLL − theta_init %s; TaDeLL − Sinapov %s" % (
                fmt(zs["sinapov"]), diff_text(d1), diff_text(d2))
            holds += "; vs Sinapov: %s" % verdict(d2, zs["sinapov"].mean)
        else:
            text += "; TaDeLL − theta_init %s" % diff_text(d1)
        add(c3, "3a", d, text, holds)

    c4 = "Warm starts from TaDeLL's zero-shot policies learn faster than PG"
    for d, run in runs.items():
        if not (run.has("warm_start", "tadell") and run.has("warm_start", "pg")):
            continue
        t, p = run.auc("warm_start", "tadell"), run.auc("warm_start", "pg")
        diff = run.diff("warm_start", "auc", "tadell", "pg")
        diff_last = run.diff("warm_start", "last", "tadell", "pg")
        add(c4, "3b-d, 4", d, "mean warm-start reward over iterations: TaDeLL %s, PG %s; TaDeLL − PG %s; "
            "at the last iteration TaDeLL − PG %s" % (fmt(t), fmt(p), diff_text(diff), diff_text(diff_last)),
            verdict(diff, p.mean))

    c5 = "On the quadrotor, TaDeLL's zero-shot policy is about as good as PG trained on the task"
    quad = runs.get("quadrotor")
    if quad and "tadell" in quad.summary.zero_shot("reward") and quad.has("warm_start", "pg"):
        t = quad.summary.zero_shot("reward")["tadell"]
        pg = quad.summary.curve("warm_start", "pg")
        diff = quad.lacking.zero_shot_vs_pg_last["tadell"]
        trials_ok = quad.lacking.zero_shot_within_5pct_of_pg_last["tadell"]
        close = diff.mean >= -0.05 * abs(pg.last.mean)
        add(c5, "4", "quadrotor", "TaDeLL zero-shot %s; PG after %d iterations %s; difference %s; within 5%% of PG "
            "in %d of %d trials" % (fmt(t), pg.iterations, fmt(pg.last), diff_text(diff), trials_ok, t.n),
            ("holds" if close else "does not hold") + " (criterion: mean at most 5% below PG's)")

    c6 = "TaDeLL's per-task runtime is flat in T, Sinapov's grows; ~100x apart at 40 tasks"
    runtime_dir = os.path.join(results, "runtime")
    runtime = RunDir(runtime_dir).runtime if os.path.isdir(runtime_dir) else None
    if runtime and "tadell" in runtime.per_task and "sinapov" in runtime.per_task:
        tadell, sinapov = runtime.per_task["tadell"], runtime.per_task["sinapov"]
        ns = sorted(tadell)
        lo, hi = ns[0], ns[-1]
        tl, th = tadell[lo].mean, tadell[hi].mean
        sl, sh = sinapov[lo].mean, sinapov[hi].mean
        ratio = runtime.sinapov_over_tadell[hi]
        add(c6, "2", "sm (runtime)", "ms per task at %d → %d tasks: TaDeLL %.2f → %.2f, Sinapov %.1f → %.1f; "
            "Sinapov / TaDeLL at %d tasks: %.0f" % (lo, hi, 1e3 * tl, 1e3 * th, 1e3 * sl, 1e3 * sh, hi, ratio),
            "flat / grows: %s; two orders of magnitude: %s" % (
                "holds" if th <= 1.25 * tl and sh >= 2 * sl else "does not hold",
                "holds" if ratio >= 50 else "does not hold (%.0fx)" % ratio))

    c7 = "More descriptor features give better zero-shot policies"
    for d, run in runs.items():
        study = run.summary.study("feature_subsets")
        subsets = sorted(v for v, methods in study.items() if "tadell" in methods)
        if not subsets:
            continue
        by_size: dict[int, list[str]] = defaultdict(list)
        for v in subsets:
            by_size[len(v.split("+"))].append(v)
        sizes = sorted(by_size)
        means = {k: _sum(study[v]["tadell"].mean for v in by_size[k]) / len(by_size[k]) for k in sizes}
        full = by_size[sizes[-1]][0]
        parts, verdicts = [], []
        for v in by_size[sizes[0]]:
            diff = run.lacking.study_pairs[("feature_subsets", "tadell", full, v)]
            parts.append("%s − %s %s" % (full, v, diff_text(diff)))
            verdicts.append(verdict(diff, study[v]["tadell"].mean))
        monotone = all(means[a] < means[b] for a, b in zip(sizes, sizes[1:]))
        add(c7, "5", d, "TaDeLL zero-shot reward, mean over subsets of 1, 2, 3 features: %s; %s" % (
            ", ".join("%.3f" % means[k] for k in sizes), "; ".join(parts)),
            "monotone in the number of features: %s; all features vs each single one: %s" % (
                "holds" if monotone else "does not hold", ", ".join(verdicts)))

    c8 = "More training tasks give better zero-shot policies"
    for d, run in runs.items():
        study = run.summary.study("train_tasks")
        ns = sorted(int(v) for v, methods in study.items() if "tadell" in methods)
        if len(ns) < 2:
            continue
        vals = {n: study[str(n)]["tadell"] for n in ns}
        diff = run.lacking.study_pairs[("train_tasks", "tadell", str(ns[-1]), str(ns[0]))]
        text = "TaDeLL zero-shot reward at %s tasks: %s; %d − %d tasks %s" % (
            ", ".join(str(n) for n in ns), ", ".join("%.3f" % vals[n].mean for n in ns), ns[-1], ns[0],
            diff_text(diff))
        if all("tademtl" in study[str(n)] for n in ns):
            text += "; TaDeMTL: %s" % ", ".join("%.3f" % study[str(n)]["tademtl"].mean for n in ns)
        add(c8, "6", d, text, verdict(diff, vals[ns[0]].mean))

    # Not a claim of the paper: how far the learners are from the model-based reference.
    for d, run in runs.items():
        if run.has("learning", "lqr") and run.has("learning", "tadell") and run.has("learning", "pg"):
            s = run.summary
            add("(reference, SPEC 7) LQR controller of each task's linearisation", "1 (dashed)", d,
                "LQR %s; after 30 iterations TaDeLL %s, PG %s" % (
                    fmt(s.curve("learning", "lqr").first), fmt(s.curve("learning", "tadell").last),
                    fmt(s.curve("learning", "pg").last)), "—")
    return out


def render(claim_rows: Sequence[ClaimRow]) -> str:
    """The markdown table of these rows, header included, one line per row."""
    lines = ["| %s | %s | %s | %s | %s |" % (r.claim, r.figure, r.domain, r.numbers, r.holds) for r in claim_rows]
    return HEADER + "".join(line + "\n" for line in lines)


def table(results: str) -> str:
    """The claim table of the reproduction in RESULTS (one run per domain
    subdirectory, and runtime/)."""
    return render(rows(results))


def check(results: str, doc_path: str) -> tuple[bool, str]:
    """Whether DOC holds table(results) exactly between the claims markers,
    and a message saying so."""
    with open(doc_path) as f:
        doc = f.read()
    if BEGIN not in doc or END not in doc:
        return False, "%s has no claims table markers" % doc_path
    t = table(results)
    current = doc.split(BEGIN, 1)[1].split(END, 1)[0]
    if current != t:
        return False, ("the claims table of %s does not match %s; regenerate it with\n  scripts/claims.py %s"
                       % (doc_path, results, results))
    return True, "claims table of %s matches %s (%d rows)" % (doc_path, results, len(t.splitlines()) - 2)
