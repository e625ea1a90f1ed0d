"""The verdict rule of the claim tables (docs/reproduction.md, "Verdicts:
the rule"), shared by scripts/claims.py (the RL claims) and
scripts/supervised_report.py (the supervised claims).

A claim "a beats b" gets two paired sign-flip tests across trials: on the
per-trial means over tasks (summary.json's comparisons) and on the
per-trial interquartile means (computed here from the per-task scores,
with the same sign-flip test and the same random sign patterns). Each is
"holds" (claimed sign, p < 0.05), "does not hold" (opposite sign, p < 0.05)
or "not shown"; the verdict is their common outcome, else
"mixed: mean X, robust Y".

The statistics (the sign-flip test, its Monte Carlo streams, the
probability of improvement and its bootstrap) are scripts/check_summary.py's
re-implementation of lib/results/statistics.h, imported rather than copied:
one Python copy of the C++ rules.

Pure Python 3 standard library.
"""
from __future__ import annotations

import math
import os
import sys
from dataclasses import dataclass
from typing import Mapping, Optional, Sequence

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import check_summary as cs  # noqa: E402  (scripts/check_summary.py)

ALPHA = 0.05
HOLDS, NOT_HOLD, NOT_SHOWN = "holds", "does not hold", "not shown"
NEGLIGIBLE = "holds, but negligible (< 1%)"


def outcome(diff: float, p: float, alpha: float = ALPHA) -> str:
    """One test's outcome for the claim diff > 0."""
    if not (math.isfinite(diff) and math.isfinite(p)) or p >= alpha or diff == 0:
        return NOT_SHOWN
    return HOLDS if diff > 0 else NOT_HOLD


def combine(mean: str, robust: str) -> str:
    """The verdict of a mean-test outcome and a robust-test outcome."""
    return mean if mean == robust else "mixed: mean %s, robust %s" % (mean, robust)


def beats(mean_diff: float, mean_p: float, robust_diff: float, robust_p: float,
          ref: Optional[float] = None) -> str:
    """The verdict of "a beats b"; `ref`, the size of the compared quantity:
    a "holds" whose mean difference is below 1% of it is negligible."""
    v = combine(outcome(mean_diff, mean_p), outcome(robust_diff, robust_p))
    if v == HOLDS and ref is not None and abs(mean_diff) < 0.01 * abs(ref):
        return NEGLIGIBLE
    return v


def criterion(mean_ok: bool, robust_ok: bool) -> str:
    """The verdict of a criterion claim ("close to") judged on the means and on the IQMs."""
    return combine(HOLDS if mean_ok else NOT_HOLD, HOLDS if robust_ok else NOT_HOLD)


def close_outcome(diff: float, p: float, margin: float = 0.02, alpha: float = ALPHA) -> str:
    """"a is close to b" (supervised): holds when |diff| < margin and p >= alpha,
    does not hold when |diff| >= margin and p < alpha, else not shown."""
    if not (math.isfinite(diff) and math.isfinite(p)):
        return NOT_SHOWN
    if abs(diff) < margin and p >= alpha:
        return HOLDS
    if abs(diff) >= margin and p < alpha:
        return NOT_HOLD
    return NOT_SHOWN


# ---------------------------------------------------------------------------
# The robust test

TaskScores = Mapping[int, Mapping[int, float]]  # trial -> task -> score


def iqm(values: Sequence[float]) -> float:
    """scipy.stats.trim_mean(values, 0.25), as summary.json's `iqm`."""
    return cs.iqm(list(values))


def per_trial(scores: TaskScores, aggregate=iqm) -> dict[int, float]:
    """trial -> the aggregate over the trial's tasks (in task order)."""
    return {r: aggregate([tasks[t] for t in sorted(tasks)]) for r, tasks in sorted(scores.items()) if tasks}


def per_trial_mean(scores: TaskScores) -> dict[int, float]:
    return per_trial(scores, lambda v: cs.fsum_seq(v) / len(v))


@dataclass(frozen=True)
class Test:
    """A paired test of d = a - b across trials: mean and s.e. of d, the
    two-sided sign-flip p, the number of trials."""
    mean: float
    se: float
    p: float
    n: int

    def negated(self) -> "Test":
        return Test(-self.mean, self.se, self.p, self.n)


def sign_flip_stream(seed: int, phase: str, statistic: str, a: str, b: str) -> "cs.Rng":
    """The stream of summary.json's paired test (phase, statistic, a, b), a
    and b in its stored order (lib/results/summary.cc)."""
    return cs.Rng.for_stream(seed, [cs.stream_label(x) for x in ("sign_flip", phase, statistic, a, b)])


def paired(va: Mapping[int, float], vb: Mapping[int, float], rng: "cs.Rng") -> Test:
    """The sign-flip test of per-trial values va - vb over the trials both have."""
    trials = [r for r in sorted(va) if r in vb]
    e = cs.paired([va[r] for r in trials], [vb[r] for r in trials], rng)
    return Test(e["mean"], e["se"], e["sign_flip_p"], e["n"])


def robust_test(a: TaskScores, b: TaskScores, seed: int, phase: str, statistic: str, names: tuple[str, str],
                swapped: bool = False, aggregate=iqm) -> Test:
    """The per-trial-aggregate test of a - b, drawing (beyond 20 trials) from
    the stream of summary.json's test of the same pair, (phase, statistic,
    names[0], names[1]) with `names` the pair as a and b; `swapped`: summary.json
    stores that test as b - a, and this one is then run as b - a and negated,
    so that it sees the very sign patterns the mean test saw."""
    va, vb = per_trial(a, aggregate), per_trial(b, aggregate)
    if swapped:
        return paired(vb, va, sign_flip_stream(seed, phase, statistic, names[1], names[0])).negated()
    return paired(va, vb, sign_flip_stream(seed, phase, statistic, names[0], names[1]))


@dataclass(frozen=True)
class Improvement:
    """P(a > b) over the (trial, task) pairs and its 95% trial-bootstrap interval."""
    p: float
    lo: float
    hi: float


def improvement(a: TaskScores, b: TaskScores, seed: int, phase: str, first: str, second: str,
                resamples: int = 2000, level: float = 0.95) -> Improvement:
    """P(a > b) by summary.json's definition and bootstrap, from the stream
    ("improvement", phase, first, second): `first`, `second` the pair in the
    order the run lists them."""
    x, y = [], []
    for r in sorted(a):
        if r not in b:
            continue
        tasks = [t for t in sorted(a[r]) if t in b[r]]
        x.append([a[r][t] for t in tasks])
        y.append([b[r][t] for t in tasks])
    rng = cs.Rng.for_stream(seed, [cs.stream_label(s) for s in ("improvement", phase, first, second)])
    e = cs.improvement(x, y, rng, resamples, level)
    return Improvement(e["p"], e["ci"][0], e["ci"][1])


def fmt_p(p: float) -> str:
    return "p = %.3f" % p if p >= 0.001 else "p < 0.001"


def fmt_diff(t: Test) -> str:
    text = ("%+.3f ± %.3f" % (t.mean, t.se)) if abs(t.mean) >= 0.001 else ("%+.1e ± %.1e" % (t.mean, t.se))
    return "%s (%s)" % (text, fmt_p(t.p))


def fmt_improvement(i: Improvement) -> str:
    return "P = %.2f [%.2f, %.2f]" % (i.p, i.lo, i.hi)
