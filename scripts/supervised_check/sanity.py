"""The sanity check of check_supervised.py (docs/supervised.md, "Checks"):
the rule of baselines.sanity on the run's re-computed zero-shot scores, on
summary.json's `sanity` block (re-computed, and its `failed` list) and on
the zero-shot baselines fitted by scikit-learn along their own path, with
those baselines' scores printed beside the run's."""
import glob
import json
import os

import numpy as np

from . import baselines as bl
from . import protocol as pr


def per_trial_means(table, metric):
    """method -> {trial: mean over the test tasks of the zero-shot metric}."""
    acc = {}
    for (exp, trial, _, task, method, n, _, m), v in table.items():
        if exp == "zero_shot" and n == "all" and m == metric:
            acc.setdefault(method, {}).setdefault(trial, []).append(v)
    return {m: {r: float(np.nanmean(v)) for r, v in by.items()} for m, by in acc.items()}


def print_sanity(label, result, metric):
    bad = []
    for m, s in sorted(result.items()):
        print("    %-17s %s - constant %+.4f (s.e. %.4f over %d trials, sign-flip p %.3f)%s" % (
            m, metric, s["difference"], s["se"], s["n"], s["p"], ": WORSE" if s["worse"] else ""))
        if s["worse"]:
            bad.append((m, "SANITY FAILED (%s): zero-shot %s scores worse than the constant model "
                        "in %s: difference %+.4f, noise (s.e.) %.4f over %d trials, sign-flip p "
                        "%.3g < %.2f" % (label, m, metric, s["difference"], s["se"], s["n"], s["p"],
                                         bl.SANITY_P)))
    return bad


def check_sanity(c, use_sklearn):
    """The sanity rule on the run's scores, on summary.json and on the
    scikit-learn baselines; returns the failures as (method, message)."""
    metric = pr.primary_metric(c.problem)
    failures = []
    if "constant" not in c.cfg["methods"] or "zero_shot" not in c.cfg["experiments"]:
        print("  sanity: no constant model or no zero-shot experiment in this run: not tested")
        return failures
    ours = bl.sanity(per_trial_means(c.table, metric))
    print("  sanity, the run's zero-shot scores (supervised.csv):")
    failures += print_sanity("the run's scores", ours, metric)
    saved = c.summary.get("sanity")
    if not isinstance(saved, dict):
        c.problems.append("summary.json has no sanity block")
    else:
        for m, s in ours.items():
            got = saved["methods"].get(m)
            if got is None:
                c.problems.append("summary.json's sanity has no %s" % m)
                continue
            c.expect("sanity block", "sanity %s difference" % m, got["difference"], s["difference"])
            if s["n"] <= 20:
                c.expect("sanity block", "sanity %s sign-flip p" % m, got["sign_flip_p"], s["p"])
            if bool(got["worse"]) != s["worse"]:
                c.problems.append("summary.json's sanity says %s worse = %s" % (m, got["worse"]))
        for m in saved.get("failed", []):
            failures.append((m, "SANITY FAILED (summary.json): sanity.failed lists %s" % m))
    n = max((s["n"] for s in ours.values()), default=0)
    if n < 6:
        print("  note: with %d trials no sign-flip p is below %.3f: the sanity rule cannot fire "
              "(it needs 6 trials or more)" % (n, 2.0 / 2 ** n if n else 1.0))
    if use_sklearn and c.csv_data:
        failures += sklearn_report(c, metric)
    return failures


def sklearn_report(c, metric):
    splits = sorted(glob.glob(os.path.join(c.run, "models", "split_trial*.json")))
    per_trial, diffs = {}, {}
    for sp in splits:
        split = json.load(open(sp))
        r = split["trial"]
        scores = bl.sklearn_zero_shot(c.cfg, c.problem, c.data, split)
        for m, by_task in scores.items():
            per_trial.setdefault(m, {})[r] = float(np.nanmean([s[metric] for s in by_task.values()]))
            run_m = "descriptor_ridge" if m == "direct" else m
            for t, s in by_task.items():
                for k, v in s.items():
                    key = ("zero_shot", r, "test", t, run_m, "all", len(split["train"]), k)
                    if key in c.table:
                        d = diffs.setdefault((m, k), [])
                        d.append(abs(v - c.table[key]))
    run = per_trial_means(c.table, metric)
    print("  zero-shot baselines by scikit-learn from the raw data (own preprocessing; "
          "'direct' is unweighted, the run's descriptor_ridge %s):" % (
              "Gamma-weighted" if (c.cfg.get("descriptor_ridge") or {}).get("gamma_weighted")
              else "unweighted"))
    for m in ("pooled", "mean", "nearest", "direct", "constant"):
        run_m = "descriptor_ridge" if m == "direct" else m
        mine = np.mean(list(per_trial[m].values()))
        theirs = np.mean(list(run[run_m].values())) if run_m in run else np.nan
        gaps = ", ".join("max |diff| %s %.2g" % (k, max(v)) for (mm, k), v in sorted(diffs.items())
                         if mm == m)
        print("    %-9s %s: sklearn %.6f, run (%s) %.6f; per test task %s" % (
            m, metric, mine, run_m, theirs, gaps or "-"))
    print("  sanity, the scikit-learn baselines:")
    return print_sanity("scikit-learn baselines", bl.sanity(per_trial), metric)
