"""The verdict of one claim of a supervised run (scripts/supervised_report.py),
by the rule of docs/reproduction.md, "Verdicts: the rule".

The mean test is summary.json's paired sign-flip test of the primary
metric (`metrics.<primary>.comparisons`: per trial, the mean over tasks);
the robust test is the same test on the per-trial IQM over tasks of the
per-task values in supervised.csv(.gz) (rows experiment = the phase,
metric = the primary metric; columns trial, task, value); P(a > b) is
`metrics.<primary>.probability_of_improvement`'s. For a metric where lower
is better (`higher_is_better` false: RMSE) every difference is turned
(b - a), so that a positive difference means a is better; summary.json's
P(a > b) already counts a lower RMSE as a win.

Pure Python 3 standard library.
"""
from __future__ import annotations

import math
import os
from typing import Any, Optional

from tadell_results import verdicts as v
from tadell_results.io import Summary, read_csv


def task_values(directory: str, experiment: str, metric: str) -> dict[str, dict[int, dict[int, float]]]:
    """method -> trial -> task -> the metric's value, from supervised.csv(.gz)
    of DIRECTORY (ValueError when a (method, trial, task) has two rows: the
    experiment has several sample sizes or task counts)."""
    out: dict[str, dict[int, dict[int, float]]] = {}
    for row in read_csv(directory, "supervised") or []:
        if row["experiment"] != experiment or row["metric"] != metric:
            continue
        tasks = out.setdefault(row["method"], {}).setdefault(int(row["trial"]), {})
        task = int(row["task"])
        if task in tasks:
            raise ValueError("%s: supervised.csv has two %s rows of %s for method %s, trial %s, task %d"
                             % (directory, experiment, metric, row["method"], row["trial"], task))
        tasks[task] = float(row["value"])
    return out


class Run:
    """A supervised run's summary.json and, loaded when first needed, its
    per-task values of the primary metric."""

    def __init__(self, directory: str, summary: dict[str, Any]):
        self.directory = directory
        self.primary = summary["primary_metric"]
        block = summary.get("metrics", {}).get(self.primary, summary)
        self.sign = 1.0 if block.get("higher_is_better", True) else -1.0
        self.summary = Summary(dict(block, bootstrap=summary.get("bootstrap", {})), directory)
        self.seed = int(summary.get("bootstrap", {}).get("seed", 1))
        self._values: dict[str, Any] = {}

    def values(self, phase: str, method: str) -> dict[int, dict[int, float]]:
        if phase not in self._values:
            self._values[phase] = task_values(self.directory, phase, self.primary)
        got = self._values[phase].get(method)
        if not got:
            raise KeyError("%s: supervised.csv has no %s rows of %s for %s" % (self.directory, phase,
                                                                               self.primary, method))
        # Turned for a lower-is-better metric: higher is then better throughout.
        return {r: {t: self.sign * x for t, x in tasks.items()} for r, tasks in got.items()}


def claim(run: Run, phase: str, statistic: str, a: str, b: str, kind: str) -> Optional[str]:
    """The table cell of the claim "a beats b" (kind "beats") or "a is close
    to b" (kind "close"): the verdict, then the mean test, the robust test
    and P(a > b); None when summary.json has no such comparison."""
    c = run.summary.comparison(phase, statistic, a, b)
    if c is None or c.mean is None or math.isnan(c.mean):
        return None
    mean = v.Test(run.sign * c.mean, c.se, c.sign_flip_p, c.n)
    swapped = run.summary.stored_swapped(phase, statistic, a, b)
    robust = v.robust_test(run.values(phase, a), run.values(phase, b), run.seed, phase, statistic, (a, b), swapped)
    if kind == "beats":
        verdict = v.beats(mean.mean, mean.p, robust.mean, robust.p)
    else:
        verdict = v.combine(v.close_outcome(mean.mean, mean.p), v.close_outcome(robust.mean, robust.p))
    i = run.summary.improvement(phase, a, b)
    text = "%s (mean %+.4f, p %.3g; IQM %+.4f, p %.3g" % (verdict, mean.mean, mean.p, robust.mean, robust.p)
    if i is not None:
        text += "; P(a > b) %.2f [%.2f, %.2f]" % i
    return text + ")"


def run_for(results: str, name: str, summary: dict[str, Any]) -> Run:
    """The Run of RESULTS/NAME, or of RESULTS itself when it is that run."""
    d = os.path.join(results, name)
    return Run(d if os.path.isdir(d) else results, summary)
