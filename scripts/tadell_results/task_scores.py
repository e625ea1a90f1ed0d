"""Per-(trial, task) scores of a run, the input of the robust verdicts.

A score is what summary.json's aggregates call one (docs/results.md,
`aggregates.scores`): for a curve (phases learning and warm_start) the
task's mean reward over iterations 0..N (statistic `auc`) and, for a warm
start, its reward at the last iteration (`last`); for zero_shot its reward; for a study's
variant its reward. They are keyed as summary.json's paired tests name
what they compare, so that a comparison's (phase, statistic, a) and
(phase, statistic, b) find a's and b's scores:

  (phase, "auc", method), ("warm_start", "last", method)   curves.csv
  ("zero_shot", "reward", method)       zero_shot.csv
  (study + "/" + method, "reward", variant)   studies.csv

and map to {trial: {task: score}}. They are read from curves.csv(.gz),
zero_shot.csv and studies.csv(.gz); a run whose curves and studies are not
committed (results/paper_trials30/) keeps them in task_scores.csv.gz, the
same scores written by `scripts/task_scores.py` (rows phase, statistic,
name, trial, task, score; every score printed with 17 significant digits,
so it reads back exactly).

Pure Python 3 standard library.
"""
from __future__ import annotations

import csv
import gzip
import io
import os
from typing import Dict, Tuple

from tadell_results.io import read_csv

Key = Tuple[str, str, str]  # (phase, statistic, name)
Scores = Dict[Key, Dict[int, Dict[int, float]]]

FILE = "task_scores.csv.gz"
HEADER = ["phase", "statistic", "name", "trial", "task", "score"]


def _sum(xs) -> float:
    """Left to right from 0.0, as the C++ summary sums (not Python's compensated sum())."""
    s = 0.0
    for x in xs:
        s += x
    return s


def _put(out: Scores, key: Key, trial: int, task: int, score: float) -> None:
    out.setdefault(key, {}).setdefault(trial, {})[task] = score


def from_curves_and_studies(directory: str) -> Scores:
    """The curve and study scores of DIRECTORY from curves.csv(.gz) and
    studies.csv(.gz) (empty when neither exists)."""
    out: Scores = {}
    rewards: dict[tuple[str, str, int, int], dict[int, float]] = {}
    for row in read_csv(directory, "curves") or []:
        key = (row["phase"], row["method"], int(row["trial"]), int(row["task"]))
        rewards.setdefault(key, {})[int(row["iteration"])] = float(row["reward"])
    for (phase, method, trial, task), by_iteration in rewards.items():
        values = [by_iteration[i] for i in sorted(by_iteration)]
        _put(out, (phase, "auc", method), trial, task, _sum(values) / len(values))
        if phase == "warm_start":  # the claims test warm starts' last iteration too
            _put(out, (phase, "last", method), trial, task, values[-1])
    for row in read_csv(directory, "studies") or []:
        _put(out, (row["study"] + "/" + row["method"], "reward", row["variant"]), int(row["trial"]),
             int(row["task"]), float(row["reward"]))
    return out


def _from_file(path: str) -> Scores:
    out: Scores = {}
    with io.TextIOWrapper(gzip.open(path), newline="") as f:
        for row in csv.DictReader(f):
            _put(out, (row["phase"], row["statistic"], row["name"]), int(row["trial"]), int(row["task"]),
                 float(row["score"]))
    return out


def read(directory: str) -> Scores:
    """Every score of the run in DIRECTORY: zero_shot.csv's, and the curves'
    and studies' from their CSVs, else from task_scores.csv.gz."""
    has_csvs = any(os.path.exists(os.path.join(directory, n + ext)) for n in ("curves", "studies")
                   for ext in (".csv", ".csv.gz"))
    path = os.path.join(directory, FILE)
    out = from_curves_and_studies(directory) if has_csvs or not os.path.exists(path) else _from_file(path)
    for row in read_csv(directory, "zero_shot") or []:
        _put(out, ("zero_shot", "reward", row["method"]), int(row["trial"]), int(row["task"]),
             float(row["reward"]))
    return out


def write(directory: str, out_path: str) -> int:
    """Write the curve and study scores of DIRECTORY (from its CSVs) to
    OUT_PATH as task_scores.csv.gz (gzip without a timestamp: the same
    scores give the same bytes); returns the number of rows."""
    scores = from_curves_and_studies(directory)
    text = io.StringIO()
    w = csv.writer(text, lineterminator="\n")
    w.writerow(HEADER)
    n = 0
    for key in sorted(scores):
        for trial in sorted(scores[key]):
            for task, score in sorted(scores[key][trial].items()):
                w.writerow(list(key) + [trial, task, "%.17g" % score])
                n += 1
    with open(out_path, "wb") as f:
        with gzip.GzipFile(filename="", mode="wb", fileobj=f, compresslevel=9, mtime=0) as g:
            g.write(text.getvalue().encode())
    return n
