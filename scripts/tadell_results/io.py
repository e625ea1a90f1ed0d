"""The one reader of a tadell results directory (docs/results.md).

A run directory holds long-format CSVs (curves, zero_shot, studies,
policies, runtime, tasks, sessions), summary.json and meta.json. A CSV is
read from X.csv if present, else from X.csv.gz (a committed reproduction
keeps the large ones compressed); both give the same rows.

summary.json is exposed through typed views (Curve, Cell, Comparison) and
the runtime summary of meta.json through Runtime. This module computes no
statistic: a JSON null (a statistic that is undefined, e.g. the standard
error of a single trial) reads as NaN, and a comparison of b - a is the
stored a - b with its mean negated.

A summary.json written before it held the auc cells, the per-trial
`values`, `zero_shot_vs_trained` and `study_comparisons` still reads; asking
for one of those fields raises SummaryFieldMissing, which names the field
and says the run predates it (rerun it with the current tadell). Nothing is
recomputed in its place.

Pure Python 3 standard library.
"""
from __future__ import annotations

import csv
import gzip
import io
import json
import math
import os
import re
from dataclasses import dataclass, field
from typing import Any, Dict, Optional, Tuple

Row = Dict[str, str]  # a CSV row, keyed by the header


def read_csv(directory: str, name: str) -> Optional[list[Row]]:
    """The rows of DIRECTORY/NAME.csv, else of DIRECTORY/NAME.csv.gz, as
    dicts keyed by the header; None when neither file exists."""
    path = os.path.join(directory, name + ".csv")
    if os.path.exists(path):
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    if os.path.exists(path + ".gz"):
        with io.TextIOWrapper(gzip.open(path + ".gz"), newline="") as f:
            return list(csv.DictReader(f))
    return None


def read_json(path: str) -> Optional[dict[str, Any]]:
    """The JSON object in PATH; None when the file does not exist."""
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def _number(x: Any) -> float:
    """A JSON number; null (a non-finite statistic) as NaN."""
    return math.nan if x is None else float(x)


class SummaryFieldMissing(LookupError):
    """A field of summary.json (docs/results.md) that this run's summary.json
    does not hold: it was written by a tadell that predates the field."""

    def __init__(self, source: str, field_path: str):
        super().__init__(source, field_path)
        self.source = source
        self.field = field_path

    def __str__(self) -> str:
        return ("%s has no `%s`: the run predates that field of summary.json (written by a tadell before "
                "summary.json held auc cells, per-trial values, zero_shot_vs_trained and study_comparisons); "
                "rerun it with the current tadell" % (self.source, self.field))


Where = Tuple[str, str]  # (summary.json's path, a field's path in it) for SummaryFieldMissing


# ---------------------------------------------------------------------------
# summary.json


@dataclass(frozen=True)
class Cell:
    """The across-trial statistic of one per-trial quantity: mean, standard
    error (ddof = 1; NaN with one trial), number of trials, where
    summary.json holds one the 95% bootstrap interval (else NaN, NaN), and
    `values`, the per-trial statistics themselves."""
    mean: float
    se: float
    n: int
    ci: tuple[float, float] = (math.nan, math.nan)
    # summary.json's `values`; None when it holds none (read them via .values)
    stored_values: Optional[tuple[float, ...]] = field(default=None, repr=False)
    where: Where = field(default=("summary.json", "?"), repr=False, compare=False)

    @property
    def values(self) -> list[float]:
        """The per-trial statistics, in trial order (the trials with rows);
        null reads as NaN. SummaryFieldMissing when summary.json has none."""
        if self.stored_values is None:
            raise SummaryFieldMissing(self.where[0], self.where[1] + ".values")
        return list(self.stored_values)

    @staticmethod
    def from_json(j: dict[str, Any], where: Where = ("summary.json", "?")) -> Cell:
        ci = j.get("ci") or [None, None]
        values = j.get("values")
        return Cell(_number(j.get("mean")), _number(j.get("se")), int(j.get("n", 0)),
                    (_number(ci[0]), _number(ci[1])),
                    None if values is None else tuple(_number(x) for x in values), where)


@dataclass(frozen=True)
class Curve:
    """phases.<phase>.<method>: the statistic at every iteration 0..iterations,
    the cells `first` and `last` (iteration 0 and the last), and `auc`."""
    iterations: int
    mean: list[float]
    se: list[float]
    ci_lo: list[float]
    ci_hi: list[float]
    first: Cell
    last: Cell
    stored_auc: Optional[Cell] = field(default=None, repr=False)  # None when summary.json has none
    where: Where = field(default=("summary.json", "?"), repr=False, compare=False)

    @property
    def auc(self) -> Cell:
        """Across trials, the per-trial mean over iterations 0..N of the
        task-mean reward. SummaryFieldMissing when summary.json has none."""
        if self.stored_auc is None:
            raise SummaryFieldMissing(self.where[0], self.where[1] + ".auc")
        return self.stored_auc

    @staticmethod
    def from_json(j: dict[str, Any], where: Where = ("summary.json", "?")) -> Curve:
        c = j["curve"]
        source, path = where
        return Curve(int(j["iterations"]), [_number(x) for x in c["mean"]], [_number(x) for x in c["se"]],
                     [_number(x) for x in c["ci_lo"]], [_number(x) for x in c["ci_hi"]],
                     Cell.from_json(j["first"], (source, path + ".first")),
                     Cell.from_json(j["last"], (source, path + ".last")),
                     Cell.from_json(j["auc"], (source, path + ".auc")) if "auc" in j else None, where)


@dataclass(frozen=True)
class Comparison:
    """A paired test across trials of d = a - b (an entry of `comparisons`,
    `zero_shot_vs_trained` or `study_comparisons`): `statistic` is first,
    last or auc (the mean over iterations) of a phase, reward of zero_shot
    or of a study's variants (phase <study>/<method>), or reward-last of
    zero_shot_vs_trained; mean and se of d; the two-sided sign-flip and
    Student-t p-values; trials with d > 0 (wins) and d < 0 (losses)."""
    phase: str
    statistic: str
    a: str
    b: str
    n: int
    mean: float
    se: float
    sign_flip_p: float
    t: float = math.nan
    t_p: float = math.nan
    wins: int = 0
    losses: int = 0

    @staticmethod
    def from_json(j: dict[str, Any]) -> Comparison:
        return Comparison(j["phase"], j["statistic"], j["a"], j["b"], int(j["n"]), _number(j["mean"]),
                          _number(j["se"]), _number(j["sign_flip_p"]), _number(j.get("t")),
                          _number(j.get("t_p")), int(j.get("wins", 0)), int(j.get("losses", 0)))

    def reversed(self) -> Comparison:
        """The same test read as b - a."""
        return Comparison(self.phase, self.statistic, self.b, self.a, self.n, -self.mean, self.se,
                          self.sign_flip_p, -self.t, self.t_p, self.losses, self.wins)


COMPARISON_LISTS = ("comparisons", "zero_shot_vs_trained", "study_comparisons")


class Summary:
    """summary.json of a run (layout: docs/results.md, lib/results/summary.h).
    `source` names it in the message of SummaryFieldMissing."""

    def __init__(self, data: dict[str, Any], source: str = "summary.json"):
        self.data = data
        self.source = source
        self.name: str = data.get("name", "")
        self.domain: str = data.get("domain", "")
        self.trials: int = int(data.get("trials", 0))
        # The phases of the three lists are distinct (a phase, zero_shot,
        # zero_shot_vs_trained, <study>/<method>): one index serves them all.
        self._comparisons = {(c["phase"], c["statistic"], c["a"], c["b"]): Comparison.from_json(c)
                             for key in COMPARISON_LISTS for c in data.get(key, [])}

    @property
    def bootstrap_level(self) -> float:
        """The level of the bootstrap intervals (`bootstrap.level`; 0.95 when
        summary.json does not say)."""
        return float(self.data.get("bootstrap", {}).get("level", 0.95))

    def phase(self, phase: str) -> dict[str, Curve]:
        """Method -> curve of every method of the phase that has one."""
        methods = self.data.get("phases", {}).get(phase, {})
        return {m: Curve.from_json(e, (self.source, "phases.%s.%s" % (phase, m)))
                for m, e in methods.items() if "curve" in e}

    def curve(self, phase: str, method: str) -> Optional[Curve]:
        e = self.data.get("phases", {}).get(phase, {}).get(method)
        return Curve.from_json(e, (self.source, "phases.%s.%s" % (phase, method))) if e and "curve" in e else None

    def zero_shot(self, statistic: str = "reward") -> dict[str, Cell]:
        """Method -> zero_shot.<method>.<statistic> (reward or jumpstart).
        Method pg is theta_init (its zero-shot policy)."""
        return {m: Cell.from_json(e[statistic], (self.source, "zero_shot.%s.%s" % (m, statistic)))
                for m, e in self.data.get("zero_shot", {}).items()}

    def comparison(self, phase: str, statistic: str, a: str, b: str) -> Optional[Comparison]:
        """The paired test of a - b, whichever order summary.json stores it
        in, from any of its three lists."""
        c = self._comparisons.get((phase, statistic, a, b))
        if c is not None:
            return c
        c = self._comparisons.get((phase, statistic, b, a))
        return c.reversed() if c is not None else None

    def stored_swapped(self, phase: str, statistic: str, a: str, b: str) -> bool:
        """Whether summary.json stores the paired test of a and b as b - a."""
        return (phase, statistic, a, b) not in self._comparisons and (phase, statistic, b, a) in self._comparisons

    def improvement(self, phase: str, a: str, b: str) -> Optional[tuple[float, float, float]]:
        """probability_of_improvement's P(a > b) of the phase (a curve phase's
        auc scores, or zero_shot's rewards) with its interval, (p, lo, hi);
        None when summary.json has no such entry."""
        for e in self.data.get("probability_of_improvement", []):
            if e.get("phase") == phase and e.get("a") == a and e.get("b") == b:
                ci = e.get("ci") or [None, None]
                return _number(e.get("p")), _number(ci[0]), _number(ci[1])
        return None

    def _require(self, key: str) -> None:
        if key not in self.data:
            raise SummaryFieldMissing(self.source, key)

    def zero_shot_vs_trained(self, method: str) -> Optional[Comparison]:
        """zero_shot_vs_trained: zero-shot method's per-trial mean reward (a)
        minus the warm-start pg curve's last iteration (b = pg, PG trained on
        the test tasks); None when the list has no such entry (no warm-start
        pg curve). SummaryFieldMissing when summary.json has no such list."""
        self._require("zero_shot_vs_trained")
        return self._comparisons.get(("zero_shot_vs_trained", "reward-last", method, "pg"))

    def study_comparison(self, study: str, method: str, a: str, b: str) -> Optional[Comparison]:
        """study_comparisons: variant a minus variant b of the study, for one
        method, on the per-trial mean reward (whichever order it is stored
        in); None when there is no such pair. SummaryFieldMissing when
        summary.json has studies but no study_comparisons."""
        if "studies" in self.data:
            self._require("study_comparisons")
        return self.comparison("%s/%s" % (study, method), "reward", a, b)

    def study(self, study: str, statistic: str = "reward") -> dict[str, dict[str, Cell]]:
        """Variant -> method -> studies.<study>.<variant>.<method>.<statistic>
        (no interval)."""
        return {v: {m: Cell.from_json(e[statistic], (self.source, "studies.%s.%s.%s.%s" % (study, v, m, statistic)))
                    for m, e in methods.items()}
                for v, methods in self.data.get("studies", {}).get(study, {}).items()}


# ---------------------------------------------------------------------------
# meta.json


@dataclass(frozen=True)
class Runtime:
    """meta.json "runtime": per method ("tadell", "sinapov") and number of
    tasks, the across-trial mean and s.e. of seconds_per_task (Cell, without
    an interval); and the ratio of Sinapov's mean to TaDeLL's per n."""
    per_task: dict[str, dict[int, Cell]]
    sinapov_over_tadell: dict[int, float]

    @staticmethod
    def from_json(j: dict[str, Any]) -> Runtime:
        per_task = {m: {int(n): Cell(_number(c["seconds_per_task_mean"]), _number(c.get("seconds_per_task_se")),
                                     int(c.get("trials", 0)))
                        for n, c in by_n.items()}
                    for m, by_n in j.items() if m != "sinapov_over_tadell"}
        ratio = {int(n): _number(r) for n, r in j.get("sinapov_over_tadell", {}).items()}
        return Runtime(per_task, ratio)


# ---------------------------------------------------------------------------
# A run directory


class RunDir:
    """One directory written by `tadell run` (it holds summary.json). CSVs
    are read on first use and kept."""

    def __init__(self, directory: str):
        self.directory = directory
        path = os.path.join(directory, "summary.json")
        data = read_json(path)
        if data is None:
            raise FileNotFoundError("%s holds no summary.json" % directory)
        self.summary = Summary(data, path)
        self.meta: dict[str, Any] = read_json(os.path.join(directory, "meta.json")) or {}
        self.basename = os.path.basename(os.path.normpath(directory))
        self.name: str = self.summary.name or self.basename
        self.domain: str = self.summary.domain
        self._rows: dict[str, Optional[list[Row]]] = {}

    def rows(self, name: str) -> Optional[list[Row]]:
        """The rows of NAME.csv[.gz] (curves, zero_shot, studies, policies,
        runtime, tasks, sessions); None when the run has no such file."""
        if name not in self._rows:
            self._rows[name] = read_csv(self.directory, name)
        return self._rows[name]

    @property
    def runtime(self) -> Optional[Runtime]:
        """meta.json's runtime summary; None when the run had no runtime study."""
        j = self.meta.get("runtime")
        return Runtime.from_json(j) if j else None


def is_run_dir(directory: str) -> bool:
    return os.path.exists(os.path.join(directory, "summary.json"))


def run_subdirs(directory: str) -> list[str]:
    """The subdirectories of DIRECTORY that are run directories, by name."""
    return [os.path.join(directory, s) for s in sorted(os.listdir(directory))
            if is_run_dir(os.path.join(directory, s))]


# ---------------------------------------------------------------------------
# Domains

# The order of the paper's domains: its figures' panels and the claim table's
# rows. The domains themselves come from the runs (run_domain, domain_runs);
# one missing from this order comes after these, by name.
PAPER_DOMAIN_ORDER = ("sm", "cartpole", "bicycle", "quadrotor")


def domain_rank(domain: str) -> int:
    """The place of DOMAIN in PAPER_DOMAIN_ORDER (after them when not in it)."""
    return PAPER_DOMAIN_ORDER.index(domain) if domain in PAPER_DOMAIN_ORDER else len(PAPER_DOMAIN_ORDER)


def _config_domain(path: str) -> Optional[str]:
    """domain.name of the config.yaml `tadell run` writes into a run
    (`domain:` and, indented under it, `name: "..."`); None when absent."""
    if not os.path.exists(path):
        return None
    in_domain = False
    with open(path) as f:
        for line in f:
            text = line.split("#", 1)[0].rstrip()
            if not text.strip():
                continue
            if not text[0].isspace():
                in_domain = text.startswith("domain:")
                flow = re.search(r"\bname:\s*\"?([^\",}\s]+)", text) if in_domain else None
                if flow:
                    return flow.group(1)
                continue
            m = re.match(r"\s+name:\s*\"?([^\"\s]+)\"?\s*$", text)
            if in_domain and m:
                return m.group(1)
    return None


def run_domain(directory: str) -> Optional[str]:
    """The domain of the run in DIRECTORY: summary.json's `domain`, else
    (a run that has not finished) config.yaml's domain.name; None when the
    directory holds neither."""
    summary = read_json(os.path.join(directory, "summary.json"))
    if summary is not None:
        return summary.get("domain") or None
    return _config_domain(os.path.join(directory, "config.yaml"))


def domain_runs(directory: str) -> list[str]:
    """The subdirectories of DIRECTORY that hold one domain's run: those
    named after a domain, the domain of a run in DIRECTORY (run_domain:
    results/paper/cartpole/) or one of PAPER_DOMAIN_ORDER; not runtime/ (a
    study run on sm). In domain order (domain_rank, then by name)."""
    subs = sorted(s for s in os.listdir(directory) if os.path.isdir(os.path.join(directory, s)))
    domains = set(PAPER_DOMAIN_ORDER) | {run_domain(os.path.join(directory, s)) for s in subs}
    return [os.path.join(directory, s) for s in sorted(subs, key=lambda s: (domain_rank(s), s)) if s in domains]
