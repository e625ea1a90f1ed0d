"""The claim table of docs/reproduction.md (the paper's claims).

Every number comes from the runs' summary.json (means, standard errors and
paired sign-flip tests across trials, computed once by the C++ summary:
the auc cells, `comparisons`, `zero_shot_vs_trained`, `study_comparisons`)
and from meta.json's runtime summary. Computed here are only what a claim
adds on top: the mean over feature subsets of one size of their summary
means, and the number of trials where TaDeLL's zero-shot reward is within
5% of trained PG's, counted on the per-trial `values` of the two cells the
comparison pairs. A summary.json that predates a field the table needs
raises io.SummaryFieldMissing naming it; nothing is recomputed from the CSVs.

A claim "holds" when the difference has the claimed sign and p < 0.05
("negligible" when it is below 1% of the compared quantity); "not shown"
when it has the claimed sign but p >= 0.05; "does not hold" when it has the
opposite sign (the criteria of the two "about as good / close" claims are
stated in their rows).

Pure Python 3 standard library.
"""
from __future__ import annotations

import os
from collections import defaultdict
from dataclasses import dataclass
from typing import Iterable, Optional, Sequence

from tadell_results import task_scores, verdicts as v
from tadell_results.io import Cell, Comparison, RunDir, domain_runs

HEADER = ("| claim | figure | domain | ours (mean ± s.e. over trials; paired sign-flip test) "
          "| robust (per-trial IQM over tasks: difference ± s.e., sign-flip test; P(a > b) [95% interval]) "
          "| holds? |\n"
          "|---|---|---|---|---|---|\n")
BEGIN, END = "<!-- claims:begin -->\n", "<!-- claims:end -->"


@dataclass(frozen=True)
class ClaimRow:
    claim: str
    figure: str
    domain: str
    numbers: str
    robust: str
    holds: str


# ---------------------------------------------------------------------------
# The table


def fmt(c: Cell) -> str:
    return "%.3f ± %.3f" % (c.mean, c.se)


def diff_text(c: Comparison) -> str:
    """A paired difference and its sign-flip p-value, as the table prints it."""
    return v.fmt_diff(v.Test(c.mean, c.se, c.sign_flip_p, c.n))


def verdict(c: Comparison, r: v.Test, ref: Optional[float] = None) -> str:
    """The rule's verdict of "a - b > 0" from the mean test `c` and the robust
    test `r`; `ref`: the size of the compared quantity (a "holds" below 1% of
    it is negligible)."""
    return v.beats(c.mean, c.sign_flip_p, r.mean, r.p, ref)


def _sum(xs: Iterable[float]) -> float:
    """Left to right from 0.0 (Python 3.12's sum() of floats is compensated)."""
    s = 0.0
    for x in xs:
        s += x
    return s


def within_5pct_count(zero_shot: Cell, trained: Cell, pair: Comparison) -> int:
    """Trials whose zero-shot reward is at least trained - 5% of |trained|,
    on the per-trial `values` of the two cells `pair` compares (they pair
    trial by trial only when both hold the same trials: the pair's n)."""
    z, t = zero_shot.values, trained.values
    if not len(z) == len(t) == pair.n:
        raise ValueError("cannot pair the per-trial values: %d zero-shot, %d trained, %d paired trials"
                         % (len(z), len(t), pair.n))
    return sum(1 for x, y in zip(z, t) if x >= y - 0.05 * abs(y))


class _Domain:
    """One domain's run, the summary.json lookups the table makes and the
    robust tests on its per-task scores (task_scores.read, loaded once)."""

    def __init__(self, run: RunDir):
        self.run = run
        self.summary = run.summary
        self.seed = int(self.summary.data.get("bootstrap", {}).get("seed", 1))
        self._scores: Optional[task_scores.Scores] = None

    def has(self, phase: str, method: str) -> bool:
        return self.summary.curve(phase, method) is not None

    def auc(self, phase: str, method: str) -> Cell:
        """phases.<phase>.<method>.auc: across trials, the per-trial mean over
        iterations of the task-mean reward."""
        return self.summary.curve(phase, method).auc

    def _found(self, c: Optional[Comparison], what: str) -> Comparison:
        if c is None:
            raise KeyError("summary.json of %s has no %s" % (self.run.directory, what))
        return c

    def diff(self, phase: str, statistic: str, a: str, b: str) -> Comparison:
        return self._found(self.summary.comparison(phase, statistic, a, b),
                           "comparison %s %s %s - %s" % (phase, statistic, a, b))

    def vs_trained(self, method: str) -> Comparison:
        return self._found(self.summary.zero_shot_vs_trained(method),
                           "zero_shot_vs_trained entry for %s" % method)

    def study_diff(self, study: str, method: str, a: str, b: str) -> Comparison:
        return self._found(self.summary.study_comparison(study, method, a, b),
                           "study_comparisons entry %s/%s %s - %s" % (study, method, a, b))

    def scores(self, key: task_scores.Key) -> v.TaskScores:
        if self._scores is None:
            self._scores = task_scores.read(self.run.directory)
        if key not in self._scores:
            raise KeyError("%s has no per-task scores %s (curves.csv, zero_shot.csv, studies.csv or %s)"
                           % (self.run.directory, "/".join(key), task_scores.FILE))
        return self._scores[key]

    def iqm_mean(self, key: task_scores.Key) -> float:
        """The across-trial mean of the per-trial IQMs of KEY's scores."""
        t = v.per_trial(self.scores(key))
        return _sum(t.values()) / len(t)

    def robust(self, phase: str, statistic: str, a: str, b: str,
               keys: Optional[tuple[task_scores.Key, task_scores.Key]] = None) -> v.Test:
        """The robust test of a - b of summary.json's test (phase, statistic,
        a, b); `keys`: the two score keys when they are not (phase,
        statistic, a) and (phase, statistic, b)."""
        ka, kb = keys or ((phase, statistic, a), (phase, statistic, b))
        swapped = self.summary.stored_swapped(phase, statistic, a, b)
        return v.robust_test(self.scores(ka), self.scores(kb), self.seed, phase, statistic, (a, b), swapped)

    def improvement(self, phase: str, a: str, b: str, keys: Optional[tuple[task_scores.Key, task_scores.Key]] = None,
                    stream_phase: Optional[str] = None) -> v.Improvement:
        """P(a > b): summary.json's entry when it has one, else computed the same way."""
        stored = self.summary.improvement(phase, a, b) if keys is None else None
        if stored is not None:
            return v.Improvement(*stored)
        ka, kb = keys or ((phase, "auc" if phase != "zero_shot" else "reward", a),
                          (phase, "auc" if phase != "zero_shot" else "reward", b))
        return v.improvement(self.scores(ka), self.scores(kb), self.seed, stream_phase or phase, a, b)

    def robust_text(self, label: str, r: v.Test, i: Optional[v.Improvement]) -> str:
        return "%s %s%s" % (label, v.fmt_diff(r), ", " + v.fmt_improvement(i) if i is not None else "")


def _name(m: str) -> str:
    return {"tadell": "TaDeLL", "pg_ella": "PG-ELLA", "pg": "PG", "tademtl": "TaDeMTL", "sinapov": "Sinapov",
            "descriptor_ridge": "ridge"}.get(m, m)


def _beats(run: _Domain, phase: str, statistic: str, a: str, b: str, ref: float) -> tuple[Comparison, str, str]:
    """summary.json's test of a - b, the robust text and the verdict."""
    d = run.diff(phase, statistic, a, b)
    r = run.robust(phase, statistic, a, b)
    i = run.improvement(phase, a, b)
    label = "%s − %s" % (_name(a), _name(b)) if phase != "zero_shot" or b != "pg" else "TaDeLL − theta_init"
    return d, run.robust_text(label, r, i), verdict(d, r, ref)


def rows(results: str) -> list[ClaimRow]:
    # One run per domain: each subdirectory named after its run's domain
    # (results/paper/sm/, ...; io.domain_runs), in the paper's order.
    runs = {os.path.basename(d): _Domain(RunDir(d)) for d in domain_runs(results)}
    out: list[ClaimRow] = []

    def add(claim: str, fig: str, domain: str, numbers: str, robust: str, holds: str) -> None:
        out.append(ClaimRow(claim, fig, domain, numbers, robust, holds))

    c1 = "TaDeLL's learning curve lies above PG-ELLA's, which lies above single-task PG"
    for d, run in runs.items():
        if not (run.has("learning", "tadell") and run.has("learning", "pg_ella") and run.has("learning", "pg")):
            continue
        t, e, p = run.auc("learning", "tadell"), run.auc("learning", "pg_ella"), run.auc("learning", "pg")
        d1, r1, v1 = _beats(run, "learning", "auc", "tadell", "pg_ella", e.mean)
        d2, r2, v2 = _beats(run, "learning", "auc", "pg_ella", "pg", p.mean)
        add(c1, "1", d, "mean reward over iterations 0-30: TaDeLL %s, PG-ELLA %s, PG %s; TaDeLL − PG-ELLA %s; "
            "PG-ELLA − PG %s" % (fmt(t), fmt(e), fmt(p), diff_text(d1), diff_text(d2)), "%s; %s" % (r1, r2),
            "TaDeLL > PG-ELLA: %s; PG-ELLA > PG: %s" % (v1, v2))

    c2 = "TaDeLL is close to TaDeMTL (except possibly cart-pole)"
    for d, run in runs.items():
        if not (run.has("learning", "tadell") and run.has("learning", "tademtl")):
            continue
        t, b = run.auc("learning", "tadell"), run.auc("learning", "tademtl")
        diff = run.diff("learning", "auc", "tadell", "tademtl")
        r = run.robust("learning", "auc", "tadell", "tademtl")
        b_iqm = run.iqm_mean(("learning", "auc", "tademtl"))
        add(c2, "1", d, "TaDeLL %s, TaDeMTL %s; TaDeLL − TaDeMTL %s" % (fmt(t), fmt(b), diff_text(diff)),
            run.robust_text("TaDeMTL %.3f; TaDeLL − TaDeMTL" % b_iqm, r,
                            run.improvement("learning", "tadell", "tademtl")),
            v.criterion(abs(diff.mean) <= 0.05 * abs(b.mean), abs(r.mean) <= 0.05 * abs(b_iqm))
            + " (criterion: the difference is at most 5% of TaDeMTL's value)")

    c3 = "TaDeLL's zero-shot policies beat theta_init and Sinapov et al. (most clearly on cart-pole)"
    for d, run in runs.items():
        zs = run.summary.zero_shot("reward")
        if not ("tadell" in zs and "pg" in zs):
            continue
        # theta_init is zero-shot method pg
        t, p0 = zs["tadell"], zs["pg"]
        d1, r1, v1 = _beats(run, "zero_shot", "reward", "tadell", "pg", p0.mean)
        text = "zero-shot reward: TaDeLL %s, theta_init %s" % (fmt(t), fmt(p0))
        robust, holds = r1, "vs theta_init: %s" % v1
        if "sinapov" in zs:
            d2, r2, v2 = _beats(run, "zero_shot", "reward", "tadell", "sinapov", zs["sinapov"].mean)
            text += ", Sinapov %s; TaDeLL − theta_init %s; TaDeLL − Sinapov %s" % (
                fmt(zs["sinapov"]), diff_text(d1), diff_text(d2))
            robust += "; " + r2
            holds += "; vs Sinapov: %s" % v2
        else:
            text += "; TaDeLL − theta_init %s" % diff_text(d1)
        add(c3, "3a", d, text, robust, holds)

    c9 = "TaDeLL's zero-shot beats a direct regression from descriptors (not a claim of the paper)"
    for d, run in runs.items():
        zs = run.summary.zero_shot("reward")
        if not ("tadell" in zs and "descriptor_ridge" in zs):
            continue
        t, r = zs["tadell"], zs["descriptor_ridge"]
        diff, robust, holds = _beats(run, "zero_shot", "reward", "tadell", "descriptor_ridge", r.mean)
        add(c9, "3a", d, "zero-shot reward: TaDeLL %s, descriptor_ridge %s; TaDeLL − descriptor_ridge %s" % (
            fmt(t), fmt(r), diff_text(diff)), robust, holds)

    c4 = "Warm starts from TaDeLL's zero-shot policies learn faster than PG"
    for d, run in runs.items():
        if not (run.has("warm_start", "tadell") and run.has("warm_start", "pg")):
            continue
        t, p = run.auc("warm_start", "tadell"), run.auc("warm_start", "pg")
        diff, robust, holds = _beats(run, "warm_start", "auc", "tadell", "pg", p.mean)
        diff_last = run.diff("warm_start", "last", "tadell", "pg")
        r_last = run.robust("warm_start", "last", "tadell", "pg")
        add(c4, "3b-d, 4", d, "mean warm-start reward over iterations: TaDeLL %s, PG %s; TaDeLL − PG %s; "
            "at the last iteration TaDeLL − PG %s" % (fmt(t), fmt(p), diff_text(diff), diff_text(diff_last)),
            "%s; at the last iteration %s" % (robust, v.fmt_diff(r_last)), holds)

    c5 = "On the quadrotor, TaDeLL's zero-shot policy is about as good as PG trained on the task"
    quad = runs.get("quadrotor")
    if quad and "tadell" in quad.summary.zero_shot("reward") and quad.has("warm_start", "pg"):
        t = quad.summary.zero_shot("reward")["tadell"]
        pg = quad.summary.curve("warm_start", "pg")
        diff = quad.vs_trained("tadell")
        trials_ok = within_5pct_count(t, pg.last, diff)
        keys = (("zero_shot", "reward", "tadell"), ("warm_start", "last", "pg"))
        r = quad.robust("zero_shot_vs_trained", "reward-last", "tadell", "pg", keys)
        pg_iqm = quad.iqm_mean(keys[1])
        i = quad.improvement("zero_shot_vs_trained", "tadell", "pg", keys)
        add(c5, "4", "quadrotor", "TaDeLL zero-shot %s; PG after %d iterations %s; difference %s; within 5%% of PG "
            "in %d of %d trials" % (fmt(t), pg.iterations, fmt(pg.last), diff_text(diff), trials_ok, t.n),
            quad.robust_text("PG after %d iterations %.3f; difference" % (pg.iterations, pg_iqm), r, i),
            v.criterion(diff.mean >= -0.05 * abs(pg.last.mean), r.mean >= -0.05 * abs(pg_iqm))
            + " (criterion: mean at most 5% below PG's)")

    _runtime_rows(results, add)
    _study_rows(runs, add)

    # Not a claim of the paper: how far the learners are from the model-based reference.
    for d, run in runs.items():
        if run.has("learning", "lqr") and run.has("learning", "tadell") and run.has("learning", "pg"):
            s = run.summary
            add("(reference) LQR controller of each task's linearisation", "1 (dashed)", d,
                "LQR %s; after 30 iterations TaDeLL %s, PG %s" % (
                    fmt(s.curve("learning", "lqr").first), fmt(s.curve("learning", "tadell").last),
                    fmt(s.curve("learning", "pg").last)), "—", "—")
    return out


def _runtime_rows(results: str, add) -> None:
    c6 = "TaDeLL's per-task runtime is flat in T, Sinapov's grows; ~100x apart at 40 tasks"
    # runtime/ (10-iteration probes) and, when present, runtime_long/ (longer
    # probes: the ratio is about probe iterations x T / (session iterations + 1)).
    for name, label in (("runtime", "sm (runtime)"), ("runtime_long", "sm (runtime, long probes)")):
        runtime_dir = os.path.join(results, name)
        runtime = RunDir(runtime_dir).runtime if os.path.isdir(runtime_dir) else None
        if not (runtime and "tadell" in runtime.per_task and "sinapov" in runtime.per_task):
            continue
        tadell, sinapov = runtime.per_task["tadell"], runtime.per_task["sinapov"]
        ns = sorted(tadell)
        lo, hi = ns[0], ns[-1]
        tl, th = tadell[lo].mean, tadell[hi].mean
        sl, sh = sinapov[lo].mean, sinapov[hi].mean
        ratio = runtime.sinapov_over_tadell[hi]
        add(c6, "2", label, "ms per task at %d → %d tasks: TaDeLL %.2f → %.2f, Sinapov %.1f → %.1f; "
            "Sinapov / TaDeLL at %d tasks: %.0f" % (lo, hi, 1e3 * tl, 1e3 * th, 1e3 * sl, 1e3 * sh, hi, ratio),
            "—", "flat / grows: %s; two orders of magnitude: %s" % (
                "holds" if th <= 1.25 * tl and sh >= 2 * sl else "does not hold",
                "holds" if ratio >= 50 else "does not hold (%.0fx)" % ratio))


def _study_rows(runs: dict, add) -> None:
    c7 = "More descriptor features give better zero-shot policies"
    for d, run in runs.items():
        study = run.summary.study("feature_subsets")
        subsets = sorted(x for x, methods in study.items() if "tadell" in methods)
        if not subsets:
            continue
        by_size: dict[int, list[str]] = defaultdict(list)
        for x in subsets:
            by_size[len(x.split("+"))].append(x)
        sizes = sorted(by_size)
        phase = "feature_subsets/tadell"
        means = {k: _sum(study[x]["tadell"].mean for x in by_size[k]) / len(by_size[k]) for k in sizes}
        iqms = {k: _sum(run.iqm_mean((phase, "reward", x)) for x in by_size[k]) / len(by_size[k]) for k in sizes}
        full = by_size[sizes[-1]][0]
        parts, robust, verdicts = [], [], []
        for x in by_size[sizes[0]]:
            diff = run.study_diff("feature_subsets", "tadell", full, x)
            r = run.robust(phase, "reward", full, x)
            i = run.improvement(phase, full, x, ((phase, "reward", full), (phase, "reward", x)))
            parts.append("%s − %s %s" % (full, x, diff_text(diff)))
            robust.append(run.robust_text("%s − %s" % (full, x), r, i))
            verdicts.append(verdict(diff, r, study[x]["tadell"].mean))
        monotone = all(means[a] < means[b] for a, b in zip(sizes, sizes[1:]))
        monotone_iqm = all(iqms[a] < iqms[b] for a, b in zip(sizes, sizes[1:]))
        add(c7, "5", d, "TaDeLL zero-shot reward, mean over subsets of 1, 2, 3 features: %s; %s" % (
            ", ".join("%.3f" % means[k] for k in sizes), "; ".join(parts)),
            "IQM, mean over subsets of 1, 2, 3 features: %s; %s" % (
                ", ".join("%.3f" % iqms[k] for k in sizes), "; ".join(robust)),
            "monotone in the number of features: %s; all features vs each single one: %s" % (
                v.criterion(monotone, monotone_iqm), ", ".join(verdicts)))

    c8 = "More training tasks give better zero-shot policies"
    for d, run in runs.items():
        study = run.summary.study("train_tasks")
        ns = sorted(int(x) for x, methods in study.items() if "tadell" in methods)
        if len(ns) < 2:
            continue
        vals = {n: study[str(n)]["tadell"] for n in ns}
        phase = "train_tasks/tadell"
        hi, lo = str(ns[-1]), str(ns[0])
        diff = run.study_diff("train_tasks", "tadell", hi, lo)
        r = run.robust(phase, "reward", hi, lo)
        i = run.improvement(phase, hi, lo, ((phase, "reward", hi), (phase, "reward", lo)))
        text = "TaDeLL zero-shot reward at %s tasks: %s; %d − %d tasks %s" % (
            ", ".join(str(n) for n in ns), ", ".join("%.3f" % vals[n].mean for n in ns), ns[-1], ns[0],
            diff_text(diff))
        if all("tademtl" in study[str(n)] for n in ns):
            text += "; TaDeMTL: %s" % ", ".join("%.3f" % study[str(n)]["tademtl"].mean for n in ns)
        add(c8, "6", d, text, run.robust_text("IQM at %s tasks: %s; %s − %s tasks" % (
            ", ".join(str(n) for n in ns), ", ".join("%.3f" % run.iqm_mean((phase, "reward", str(n))) for n in ns),
            hi, lo), r, i), verdict(diff, r, vals[ns[0]].mean))


def render(claim_rows: Sequence[ClaimRow], more: Optional[Sequence[str]] = None, more_trials: int = 0) -> str:
    """The markdown table of these rows, header included, one line per row;
    with `more`, a last column of the verdicts of the same rows from a run
    with `more_trials` trials."""
    if more is None:
        lines = ["| %s | %s | %s | %s | %s | %s |" % (r.claim, r.figure, r.domain, r.numbers, r.robust, r.holds)
                 for r in claim_rows]
        return HEADER + "".join(line + "\n" for line in lines)
    header = (HEADER.split("\n")[0] + " holds at %d trials? |\n" % more_trials
              + HEADER.split("\n")[1] + "---|\n")
    lines = ["| %s | %s | %s | %s | %s | %s | %s |" % (r.claim, r.figure, r.domain, r.numbers, r.robust, r.holds, m)
             for r, m in zip(claim_rows, more)]
    return header + "".join(line + "\n" for line in lines)


def _trials(results: str) -> int:
    """The number of trials of the domain runs in RESULTS (all must agree)."""
    ns = {RunDir(d).summary.data["trials"] for d in domain_runs(results)}
    if len(ns) != 1:
        raise ValueError("the runs of %s have different numbers of trials: %s" % (results, sorted(ns)))
    return ns.pop()


def more_trials_verdicts(base: Sequence[ClaimRow], more: Sequence[ClaimRow]) -> list[str]:
    """The verdict of each row of `base` in `more` (matched by claim and
    domain); ValueError naming a row `more` lacks."""
    found = {(r.claim, r.domain): r.holds for r in more}
    missing = [(r.claim, r.domain) for r in base if (r.claim, r.domain) not in found]
    if missing:
        raise ValueError("the run with more trials has no row for %s" % "; ".join("%s (%s)" % m for m in missing))
    return [found[(r.claim, r.domain)] for r in base]


def changes(base: Sequence[ClaimRow], verdicts: Sequence[str], trials: int, more_trials: int) -> str:
    """A markdown list of the rows whose verdict differs between the two runs."""
    lines = ["- %s (%s): %s at %d trials, %s at %d" % (r.claim, r.domain, r.holds, trials, v, more_trials)
             for r, v in zip(base, verdicts) if r.holds != v]
    head = "\nVerdicts that change from %d to %d trials (%d of %d rows):\n\n" % (
        trials, more_trials, len(lines), len(base))
    return head + ("".join(line + "\n" for line in lines) if lines else "- none\n")


def table(results: str, more: Optional[str] = None) -> str:
    """The claim table of the reproduction in RESULTS (one run per domain
    subdirectory, and runtime/); with MORE, the same protocol with more
    trials: its verdicts as a last column, the list of those that change,
    and its own table."""
    base = rows(results)
    if more is None:
        return render(base)
    more_rows = rows(more)
    verdicts = more_trials_verdicts(base, more_rows)
    n, n_more = _trials(results), _trials(more)
    return (render(base, verdicts, n_more) + changes(base, verdicts, n, n_more)
            + "\nThe same claims at %d trials (`%s`):\n\n" % (n_more, os.path.basename(os.path.normpath(more)))
            + render(more_rows))


def check(results: str, doc_path: str, more: Optional[str] = None) -> tuple[bool, str]:
    """Whether DOC holds table(results, more) exactly between the claims
    markers, and a message saying so."""
    with open(doc_path) as f:
        doc = f.read()
    if BEGIN not in doc or END not in doc:
        return False, "%s has no claims table markers" % doc_path
    t = table(results, more)
    current = doc.split(BEGIN, 1)[1].split(END, 1)[0]
    if current != t:
        again = results + (" --more %s" % more if more else "")
        return False, ("the claims table of %s does not match %s; regenerate it with\n  scripts/claims.py %s"
                       % (doc_path, again, again))
    n = sum(1 for line in t.splitlines() if line.startswith("| ") and not line.startswith("| claim |"))
    return True, "claims table of %s matches %s (%d rows)" % (
        doc_path, results + (" and " + more if more else ""), n)
