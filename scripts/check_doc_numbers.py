#!/usr/bin/env python3
"""Every number the docs quote from a committed result file, recomputed from that file.

README.md, docs/reproduction.md, docs/results.md and docs/supervised.md
quote numbers from the committed runs (results/paper/, results/paper_trials30/,
results/ablation/, results/runtime/, results/supervised/; docs/supervised.md's
entries are in tadell_results/doc_supervised.py). This check recomputes each quoted number from its file
and fails when one differs, so that a number cannot go stale unnoticed.
The claim table between docs/reproduction.md's claims markers is checked
by `scripts/claims.py --check` (ctest reproduction_claims) and
results/supervised/tables.md by `scripts/supervised_report.py --check`;
not checked, because no committed file holds them, are timings and the
sections the docs mark as history (docs/results.md's 0.1.0 tuning sweeps,
the first reproduction's verdict column, whose files are in git history).

Two kinds of entries, listed below in TABLES and QUOTES (the engine is
tadell_results/doc_check.py):

  Quote(doc, pattern, compute)   `pattern`, a regular expression in which
      every space matches any run of white space (so a quote may wrap),
      must match DOC exactly once; its groups, as strings, must equal what
      compute(r) returns (a list of strings, one per group), r being a
      doc_check.Results. A sentence edited so that it no longer matches
      fails too: edit its entry with it.
  Table(doc, header, compute, nth=0, of=1)   the table of DOC whose header
      line is `header` (the nth of `of` tables with that header) must
      consist of exactly the lines compute(r) returns, the header and its
      |---| line included.

To add an entry, e.g. for docs/supervised.md: add the doc to DOCS and
append to QUOTES
    Quote("docs/supervised.md", r"TaDeLL's zero-shot RMSE is (\\S+)",
          lambda r: [f3(r.summary("supervised/school")["metrics"]["rmse"]
                        ["zero_shot"]["tadell"]["reward"]["mean"])]),
(r.summary(run), r.cell(run, "dotted.path"), r.comparison(run, phase,
statistic, a, b), r.improvement(run, phase, a, b), r.rows(run, "zero_shot")
and r.json(path) read any run under results/), or a Table whose compute
builds the rows. `--print` prints what every entry computes (a Table as
the markdown to paste into the doc after a rerun), `--doc FILE` restricts
the check to one doc, `--root DIR` reads the docs and results/ of another
checkout.

Pure Python 3 standard library (any python3).

usage: check_doc_numbers.py [--print] [--doc FILE] [--root DIR]
"""
import argparse
import os
import re
import subprocess
import sys
from typing import List

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(REPO, "scripts"))
import check_summary as cs  # noqa: E402  (the C++ statistics' Python re-implementation)
from tadell_results.doc_check import (Quote, Results, Table, after, check, f3, interval, p2, pct, pm,  # noqa: E402
                                      spm, table_lines)

DOCS = ["README.md", "docs/reproduction.md", "docs/results.md", "docs/supervised.md"]
DOMAINS = ["sm", "cartpole", "bicycle", "quadrotor"]


# --- the tables ---------------------------------------------------------------

ABLATION_HEADER = ("| domain | variant | TaDeLL learning | TaDeLL zero-shot (mean ± s.e.) | median | IQM "
                   "| unstable | Sinapov zero-shot |")


def ablation_table(r: Results) -> List[str]:
    out = subprocess.run([sys.executable, os.path.join(REPO, "scripts", "ablation_table.py"),
                          r.path("ablation")], capture_output=True, text=True, check=True).stdout
    return out.rstrip("\n").split("\n")


def point(r: Results, domain: str, variant: str) -> str:
    return "ablation/%s/points/variant=%s" % (domain, variant)


def guard_pick(r: Results, domain: str) -> str:
    with open(r.path(point(r, domain, "shipped+guard") + "/config.yaml")) as f:
        text = f.read()
    # The tadell block's guard (the first zero_shot_guard key; tademtl's follows).
    return re.search(r'zero_shot_guard: "(\w+)"', text).group(1)


GUARD_HEADER = ("| domain | guard (tuning tasks' pick) | TaDeLL zero-shot before: mean ± s.e. / median / IQM "
                "/ unstable | after: mean ± s.e. / median / IQM / unstable | after − before (paired, sign-flip p) |")


def guard_table(r: Results) -> List[str]:
    lines = [GUARD_HEADER, "|---|---|---|---|---|"]
    for d in DOMAINS:
        cells = []
        for v in ("shipped", "shipped+guard"):
            z = r.summary(point(r, d, v))["zero_shot"]["tadell"]
            c = z["reward"]
            cells.append("%s / %s / %s / %.1f%%" % (pm(c), f3(c["median"]), f3(c["iqm"]),
                                                      100 * z["unstable_fraction"]))
        before = r.summary(point(r, d, "shipped"))["zero_shot"]["tadell"]["reward"]["values"]
        after = r.summary(point(r, d, "shipped+guard"))["zero_shot"]["tadell"]["reward"]["values"]
        t = cs.paired(after, before, None)
        lines.append("| %s | %s | %s | %s | %+.4f (p = %.3f) |" % (d, guard_pick(r, d), cells[0], cells[1],
                                                                   t["mean"], t["sign_flip_p"]))
    return lines


def unstable_changes(r: Results, domain: str) -> List[str]:
    """[unstable before, after, stabilised, destabilised] of TaDeLL's zero-shot policies."""
    radius = {}
    for v in ("shipped", "shipped+guard"):
        radius[v] = {(x["trial"], x["task"]): float(x["spectral_radius"])
                     for x in r.rows(point(r, domain, v), "zero_shot") if x["method"] == "tadell"}
    a, b = radius["shipped"], radius["shipped+guard"]
    return [str(sum(x >= 1 for x in a.values())), str(sum(x >= 1 for x in b.values())),
            str(sum(1 for k in a if a[k] >= 1 and b[k] < 1)), str(sum(1 for k in a if a[k] < 1 and b[k] >= 1))]


ROBUST_HEADER = ("| domain | TaDeLL median / IQM | unstable | Sinapov median / IQM | unstable "
                 "| P(TaDeLL > Sinapov) |")
PRETTY = {"sm": "sm", "cartpole": "cart-pole", "bicycle": "bicycle", "quadrotor": "quadrotor"}


def robust_table(r: Results) -> List[str]:
    lines = [ROBUST_HEADER, "|---|---|---|---|---|---|"]
    for d in DOMAINS:
        z = r.summary("paper/" + d)["zero_shot"]
        t, s = z["tadell"], z["sinapov"]
        i = r.improvement("paper/" + d, "zero_shot", "tadell", "sinapov")
        lines.append("| %s | %s / %s %s | %s | %s / %s %s | %s | %.3f %s |" % (
            PRETTY[d], f3(t["reward"]["median"]), f3(t["reward"]["iqm"]), interval(t["reward"], "iqm_ci"),
            pct(t["unstable_fraction"]), f3(s["reward"]["median"]), f3(s["reward"]["iqm"]),
            interval(s["reward"], "iqm_ci"), pct(s["unstable_fraction"]), i["p"], interval(i)))
    return lines


RIDGE_HEADER = ("| domain | trials | TaDeLL mean ± s.e. | median / IQM | unstable | descriptor_ridge mean ± s.e. "
                "| median / IQM | unstable | P(TaDeLL > ridge) | warm-start auc TaDeLL − ridge |")


def ridge_table(r: Results, paper: str) -> List[str]:
    lines = [RIDGE_HEADER, "|---|---|---|---|---|---|---|---|---|---|"]
    for d in DOMAINS:
        run = "%s/%s" % (paper, d)
        s = r.summary(run)
        cells = []
        for m in ("tadell", "descriptor_ridge"):
            z = s["zero_shot"][m]
            cells.append("%s | %s / %s | %.1f%%" % (pm(z["reward"]), f3(z["reward"]["median"]),
                                                   f3(z["reward"]["iqm"]), 100 * z["unstable_fraction"]))
        i = r.improvement(run, "zero_shot", "tadell", "descriptor_ridge")
        w = r.comparison(run, "warm_start", "auc", "tadell", "descriptor_ridge")
        lines.append("| %s | %d | %s | %s | %.3f %s | %+.3f ± %.3f (p = %.3g) |" % (
            d, s["trials"], cells[0], cells[1], i["p"], interval(i), w["mean"], w["se"], w["sign_flip_p"]))
    return lines


SIDE_HEADER = ("| claim | domain | first reproduction (0.2.1, literal settings; mean test only) "
               "| 0.4.0 (shipped settings, 7 trials) | 0.4.0 at 30 trials |")
SIDE_CLAIMS = {
    "TaDeLL > PG-ELLA > PG (Fig. 1)": "TaDeLL's learning curve lies above",
    "TaDeLL close to TaDeMTL (Fig. 1)": "TaDeLL is close to TaDeMTL",
    "zero-shot beats theta_init and Sinapov (Fig. 3a)": "TaDeLL's zero-shot policies beat",
    "warm starts beat PG (Fig. 3b-d, 4)": "Warm starts from",
    "quadrotor zero-shot ≈ trained PG (Fig. 4)": "On the quadrotor",
    "runtime flat vs growing, ~100x (Fig. 2)": "TaDeLL's per-task runtime",
    "more features, better zero-shot (Fig. 5)": "More descriptor features",
    "more training tasks, better zero-shot (Fig. 6)": "More training tasks",
    "zero-shot beats the direct regression (not in the paper)": "TaDeLL's zero-shot beats a direct",
}


def side_by_side_table(r: Results) -> List[str]:
    """docs/reproduction.md's verdicts of the two reproductions side by side:
    the first reproduction's column is history (its files are in git
    history), the other two are the claim table's verdicts at 7 and 30
    trials (tadell_results.claims)."""
    from tadell_results import claims
    with open(os.path.join(r.root, REPRO)) as f:
        doc = table_lines(f.read(), SIDE_HEADER)
    verdicts = [{(x.claim, x.domain): x.holds for x in claims.rows(r.path(p))} for p in ("paper", "paper_trials30")]
    lines = doc[:2]
    for line in doc[2:]:
        cells = [c.strip() for c in line.strip("|").split(" | ")]
        start = SIDE_CLAIMS.get(cells[0], cells[0])
        found = [[v for (claim, domain), v in vs.items() if claim.startswith(start) and domain == cells[1]]
                 for vs in verdicts]
        got = [x[0] if len(x) == 1 else "(no such claim row)" for x in found]
        lines.append("| %s | %s | %s | %s | %s |" % (cells[0], cells[1], cells[2], got[0], got[1]))
    return lines


# --- docs/results.md: the measured runs -----------------------------------------

PG_HEADER = "| domain | iteration 0 | iteration 30 | command |"


def pg_table(r: Results) -> List[str]:
    lines = [PG_HEADER, "|---|---|---|---|"]
    for d in DOMAINS:
        pg = r.summary("paper/" + d)["phases"]["learning"]["pg"]
        lines.append("| `%s` | %s | %s | `build/tadell run configs/%s.yaml` |" % (d, pm(pg["first"]), pm(pg["last"]), d))
    return lines


METHODS_HEADER = "| per-trial task mean, mean ± s.e. over 7 trials | sm | cart-pole | bicycle | quadrotor |"
NAMES = {"pg": "PG", "pg_ella": "PG-ELLA", "tadell": "TaDeLL", "go_mtl": "GO-MTL", "tademtl": "TaDeMTL",
         "sinapov": "Sinapov et al.", "descriptor_ridge": "descriptor_ridge", "lqr": "LQR"}


def coherence(s: dict, part: str) -> str:
    v = [e[part] for e in s["coherence"]["tadell"] if e[part] is not None]
    if not v:
        return "undefined (k = 1)"
    mean, se = cs.mean_se(v)
    return "%.3f ± %.3f" % (mean, se)


def methods_table(r: Results) -> List[str]:
    """docs/results.md's table of every method on the four domains."""
    rows = []
    runs = [r.summary("paper/" + d) for d in DOMAINS]

    def add(label, fn):
        rows.append("| %s | %s |" % (label, " | ".join(fn(s, d) for s, d in zip(runs, DOMAINS))))

    for m in ("pg", "pg_ella", "tadell", "go_mtl", "tademtl"):
        add("learning, iteration 0 / 30: %s" % NAMES[m], lambda s, d, m=m: "%s / %s" % (
            pm(s["phases"]["learning"][m]["first"]), pm(s["phases"]["learning"][m]["last"])))
    for a, b in (("tadell", "pg"), ("tadell", "pg_ella"), ("tadell", "tademtl")):
        add("paired %s − %s, iteration 0 / 30" % (NAMES[a], NAMES[b]), lambda s, d, a=a, b=b: "%s / %s" % (
            spm(r.comparison("paper/" + d, "learning", "first", a, b)),
            spm(r.comparison("paper/" + d, "learning", "last", a, b))))
    for m in ("pg", "tadell", "tademtl", "sinapov", "descriptor_ridge"):
        label = "theta_init" if m == "pg" else NAMES[m]
        add("zero-shot on the test tasks: %s" % label, lambda s, d, m=m: pm(s["zero_shot"][m]["reward"]))
    add("zero-shot jumpstart of TaDeLL (trials with a gain)", lambda s, d: "%s (%d of %d)" % (
        spm(s["zero_shot"]["tadell"]["jumpstart"]), sum(x > 0 for x in s["zero_shot"]["tadell"]["jumpstart"]["values"]),
        s["trials"]))
    for m in ("pg", "tadell", "sinapov"):
        label = "PG from theta_init" if m == "pg" else "PG from %s's zero-shot policy" % NAMES[m]
        add("warm start, last iteration: %s" % label, lambda s, d, m=m: pm(s["phases"]["warm_start"][m]["last"]))
    add("mutual coherence M(L) / M(K) of TaDeLL", lambda s, d: "%s / %s" % (coherence(s, "L"), coherence(s, "K"))
        if coherence(s, "L") != "undefined (k = 1)" else "undefined (k = 1)")
    return [METHODS_HEADER, "|---|---|---|---|---|"] + rows


RUNTIME_HEADER = "| tasks | TaDeLL (ms/task) | Sinapov et al. (ms/task) | Sinapov / TaDeLL |"


def runtime_table(r: Results) -> List[str]:
    rt = r.json("runtime/meta.json")["runtime"]
    lines = [RUNTIME_HEADER, "|---|---|---|---|"]
    for n in sorted(rt["tadell"], key=int):
        t, s = rt["tadell"][n], rt["sinapov"][n]
        lines.append("| %s | %.2f ± %.2f | %.2f ± %.2f | %.1f |" % (
            n, 1e3 * t["seconds_per_task_mean"], 1e3 * t["seconds_per_task_se"], 1e3 * s["seconds_per_task_mean"],
            1e3 * s["seconds_per_task_se"], rt["sinapov_over_tadell"][n]))
    return lines


# --- the entries --------------------------------------------------------------

def zs(r: Results, run: str, m: str, key: str = "mean") -> float:
    return r.summary(run)["zero_shot"][m]["reward"][key]


def vs_trained(r: Results, run: str, m: str) -> dict:
    return r.comparison(run, "zero_shot_vs_trained", "reward-last", m, "pg", lists=("zero_shot_vs_trained",))


REPRO = "docs/reproduction.md"
RESULTS = "docs/results.md"

TABLES = [
    Table(REPRO, ABLATION_HEADER, ablation_table),
    Table(REPRO, GUARD_HEADER, guard_table),
    Table(REPRO, ROBUST_HEADER, robust_table),
    Table(REPRO, SIDE_HEADER, side_by_side_table),
    Table(REPRO, RIDGE_HEADER, lambda r: ridge_table(r, "paper"), nth=0, of=2),
    Table(REPRO, RIDGE_HEADER, lambda r: ridge_table(r, "paper_trials30"), nth=1, of=2),
    Table(RESULTS, PG_HEADER, pg_table),
    Table(RESULTS, METHODS_HEADER, methods_table),
    Table(RESULTS, RUNTIME_HEADER, runtime_table),
]

def protocol(r: Results, run: str) -> List[str]:
    """training, tuning, test tasks and trials of a committed run's config.yaml."""
    with open(r.path(run + "/config.yaml")) as f:
        text = f.read()
    tasks = re.search(r"^tasks:.*?\n((?:  .*\n)+)", text, re.M).group(1)
    get = {k: re.search(r"^  %s: (\d+)" % k, tasks, re.M).group(1) for k in ("train", "tune", "test")}
    return [get["train"], get["tune"], get["test"], re.search(r"^trials: (\d+)", text, re.M).group(1)]


QUOTES = [
    # The committed supervised runs' own wall times (the idle estimate of the reproduction's time).
    Quote(REPRO, r"\(`meta.json` `wall_seconds`, (\d+) s for the five data-set runs",
          lambda r: ["%.0f" % sum(r.json("supervised/%s/meta.json" % n)["wall_seconds"] for n in (
              "school", "landmine", "synthetic_regression", "synthetic_classification", "landmine_ella"))]),
    Quote("README.md", r"the paper's protocol: (\d+) training, (\d+) tuning, (\d+) test tasks, (\d+) trials,",
          lambda r: protocol(r, "paper/quadrotor")),
    # The guard on the quadrotor: unstable before and after, stabilised, destabilised.
    Quote(REPRO, r"the guard stabilises (\d+) of its (\d+) unstable zero-shot policies and destabilises (\d+)"
                 r" stable ones \((\d+) unstable after\)",
          lambda r: [unstable_changes(r, "quadrotor")[i] for i in (2, 0, 3, 1)]),
    # The direct regression's zero-shot against PG trained on the task (quadrotor).
    Quote(REPRO, r"beats PG trained for 100 iterations on the task: (\S+) per step \(p = (\S+)\) at 7 trials"
                 r" and (\S+) \(p = (\S+)\) at 30 \(`zero_shot_vs_trained`; (\d+) of 7 and (\d+) of 30 trials\)",
          lambda r: ["%+.4f" % vs_trained(r, "paper/quadrotor", "descriptor_ridge")["mean"],
                     "%.3f" % vs_trained(r, "paper/quadrotor", "descriptor_ridge")["sign_flip_p"],
                     "%+.4f" % vs_trained(r, "paper_trials30/quadrotor", "descriptor_ridge")["mean"],
                     "%.3f" % vs_trained(r, "paper_trials30/quadrotor", "descriptor_ridge")["sign_flip_p"],
                     str(vs_trained(r, "paper/quadrotor", "descriptor_ridge")["wins"]),
                     str(vs_trained(r, "paper_trials30/quadrotor", "descriptor_ridge")["wins"])]),
    Quote(REPRO, r"of 280 it stabilises (\d+) of the (\d+) unstable ones and destabilises (\d+) stable ones"
                 r" \((\d+) after\)",
          lambda r: [unstable_changes(r, "quadrotor")[i] for i in (2, 0, 3, 1)]),
    Quote(REPRO, r"IQM of TaDeLL / PG-ELLA / PG: sm (\S+) / (\S+) / (\S+), cart-pole (\S+) / (\S+) / (\S+), "
                 r"bicycle (\S+) / (\S+) / (\S+), quadrotor (\S+) / (\S+) / (\S+)\.",
          lambda r: [f3(r.cell("paper/" + d, "phases.learning.%s.auc.iqm" % m))
                     for d in DOMAINS for m in ("tadell", "pg_ella", "pg")]),
]


def zs_row(r: Results, run: str, method: str, trial: int, task: int) -> dict:
    for x in r.rows(run, "zero_shot"):
        if x["method"] == method and int(x["trial"]) == trial and int(x["task"]) == task:
            return x
    raise LookupError("%s/zero_shot.csv has no row %s %d %d" % (run, method, trial, task))


def learning_auc(r: Results, run: str, m: str, key: str) -> str:
    return f3(r.cell(run, "phases.learning.%s.auc.%s" % (m, key)))


QUOTES += [
    # Robust statistics: the single tasks behind Sinapov et al.'s sm and bicycle means.
    Quote(REPRO, r"\(trial 1,\s+task 37: (\S+) per step, where the reused policy",
          lambda r: ["%.0f" % float(zs_row(r, "paper/sm", "sinapov", 1, 37)["reward"])]),
    Quote(REPRO, r"spectral radius (\S+), and the state grows for 100 steps; that trial's mean is (\S+)\)",
          lambda r: ["%.2f" % float(zs_row(r, "paper/sm", "sinapov", 1, 37)["spectral_radius"]),
                     "%.1f" % r.summary("paper/sm")["zero_shot"]["sinapov"]["reward"]["values"][1]]),
    Quote(REPRO, r"\(trial 4, task 37: (\S+) per step\)",
          lambda r: ["%.0f" % float(zs_row(r, "paper/bicycle", "sinapov", 4, 37)["reward"])]),
    Quote(REPRO, r"(\S+) against PG-ELLA's (\S+), but its median \((\S+)\) and IQM \((\S+)\) are PG-ELLA's"
                 r" \((\S+), (\S+)\)",
          lambda r: [learning_auc(r, "paper/bicycle", "tadell", "mean"), learning_auc(r, "paper/bicycle", "pg_ella", "mean"),
                     learning_auc(r, "paper/bicycle", "tadell", "median"), learning_auc(r, "paper/bicycle", "tadell", "iqm"),
                     learning_auc(r, "paper/bicycle", "pg_ella", "median"),
                     learning_auc(r, "paper/bicycle", "pg_ella", "iqm")]),
]


_ROWS = {}


def claim_row(r: Results, paper: str, prefix: str, domain: str):
    """The claim table's row (tadell_results.claims) of the run set PAPER."""
    from tadell_results import claims
    if paper not in _ROWS:
        _ROWS[paper] = claims.rows(r.path(paper))
    found = [x for x in _ROWS[paper] if x.claim.startswith(prefix) and x.domain == domain]
    if len(found) != 1:
        raise LookupError("%s: %d claim rows %r (%s)" % (paper, len(found), prefix, domain))
    return found[0]


def unstable30(r: Results, d: str, m: str) -> str:
    return "%.1f%%" % (100 * r.summary("paper_trials30/" + d)["zero_shot"][m]["unstable_fraction"])


def worst(r: Results, run: str, m: str, k: int) -> List[str]:
    v = sorted(float(x["reward"]) for x in r.rows(run, "zero_shot") if x["method"] == m)
    return ["%.0f" % x for x in v[:k]]


QUOTES += [
    Quote(REPRO, r"on cart-pole by both tests at 30 trials \(mean (\S+), p = (\S+); IQM (\S+), p < 0.001\)",
          lambda r: (lambda n, b: [after(n, "40 − 10 tasks ")[0], after(n, "40 − 10 tasks ", 3)[2],
                                   after(b, "40 − 10 tasks ")[0]])(
              claim_row(r, "paper_trials30", "More training tasks", "cartpole").numbers,
              claim_row(r, "paper_trials30", "More training tasks", "cartpole").robust)),
    Quote(REPRO, r"on sm only the mean test finds it \((\S+), p = (\S+); IQM (\S+), p = (\S+):",
          lambda r: (lambda n, b: [after(n, "40 − 10 tasks ")[0], after(n, "40 − 10 tasks ", 3)[2],
                                   after(b, "40 − 10 tasks ")[0], after(b, "40 − 10 tasks ", 3)[2]])(
              claim_row(r, "paper_trials30", "More training tasks", "sm").numbers,
              claim_row(r, "paper_trials30", "More training tasks", "sm").robust)),
    Quote(REPRO, r"PG-ELLA's on sm by both tests \(mean (\S+) per step, IQM (\S+), both p < 0.001\)",
          lambda r: [after(claim_row(r, "paper_trials30", "TaDeLL's learning", "sm").numbers, "TaDeLL − PG-ELLA ")[0],
                     after(claim_row(r, "paper_trials30", "TaDeLL's learning", "sm").robust, "TaDeLL − PG-ELLA ")[0]]),
    Quote(REPRO, r"on cart-pole by the robust test \(IQM (\S+), p = (\S+)\)",
          lambda r: after(claim_row(r, "paper_trials30", "TaDeLL's learning", "cartpole").robust,
                          "TaDeLL − PG-ELLA ", 3)[0::2]),
    Quote(REPRO, r"\(TaDeLL (\S+),\s+descriptor_ridge (\S+); at 7 trials none\); TaDeLL's worst is (\S+) per step"
                 r" \(the regression's (\S+) and (\S+)\)",
          lambda r: [unstable30(r, "bicycle", "tadell"), unstable30(r, "bicycle", "descriptor_ridge")]
          + worst(r, "paper_trials30/bicycle", "tadell", 1) + worst(r, "paper_trials30/bicycle", "descriptor_ridge", 2)),
    Quote(REPRO, r"zero-shot mean \((\S+)\) falls below theta_init's \((\S+)\) and the warm starts' mean below PG's,"
                 r" while its median \((\S+)\) is far above theta_init's \((\S+)\)",
          lambda r: [f3(zs(r, "paper_trials30/bicycle", "tadell")), f3(zs(r, "paper_trials30/bicycle", "pg")),
                     f3(zs(r, "paper_trials30/bicycle", "tadell", "median")),
                     f3(zs(r, "paper_trials30/bicycle", "pg", "median"))]),
    Quote(REPRO, r"\(zero-shot over theta_init (\S+), over Sinapov (\S+), warm starts (\S+), each p < 0.001\)",
          lambda r: [after(claim_row(r, "paper_trials30", "TaDeLL's zero-shot policies", "bicycle").robust,
                           "TaDeLL − theta_init ")[0],
                     after(claim_row(r, "paper_trials30", "TaDeLL's zero-shot policies", "bicycle").robust,
                           "TaDeLL − Sinapov ")[0],
                     after(claim_row(r, "paper_trials30", "Warm starts", "bicycle").robust, "TaDeLL − PG ")[0]]),
    Quote(REPRO, r"whose PG-ELLA learning means are (\S+) and (\S+), and holds by the IQMs \((\S+), p < 0.001\)",
          lambda r: ["%.3f" % r.cell("paper_trials30/bicycle", "phases.learning.pg_ella.auc.values")[t] for t in (8, 19)]
          + [after(claim_row(r, "paper_trials30", "TaDeLL's learning", "bicycle").robust, "PG-ELLA − PG ")[0]]),
    Quote(REPRO, r"warm starts' mean advantage over PG is \"not shown\" at 30 trials \((\S+) ± (\S+), p = (\S+)\)"
                 r" where the IQMs' is clear \((\S+), p < 0.001\)",
          lambda r: after(claim_row(r, "paper_trials30", "Warm starts", "quadrotor").numbers, "TaDeLL − PG ", 3)[:2]
          + [p2(after(claim_row(r, "paper_trials30", "Warm starts", "quadrotor").numbers, "TaDeLL − PG ", 3)[2]),
             after(claim_row(r, "paper_trials30", "Warm starts", "quadrotor").robust, "TaDeLL − PG ")[0]]),
    Quote(REPRO, r"falls significantly below Sinapov's \((\S+), p = (\S+)\) while the IQMs are even \((\S+), p = (\S+)\):"
                 r" both \"mixed\", both the (\S+) unstable",
          lambda r: after(claim_row(r, "paper_trials30", "TaDeLL's zero-shot policies", "quadrotor").numbers,
                          "TaDeLL − Sinapov ", 3)[0::2]
          + [after(claim_row(r, "paper_trials30", "TaDeLL's zero-shot policies", "quadrotor").robust,
                   "TaDeLL − Sinapov ")[0],
             p2(after(claim_row(r, "paper_trials30", "TaDeLL's zero-shot policies", "quadrotor").robust,
                      "TaDeLL − Sinapov ", 3)[2]),
             unstable30(r, "quadrotor", "tadell")]),
    Quote(REPRO, r"on cart-pole neither test shows a difference \(mean (\S+) ± (\S+), p = (\S+); IQM (\S+), p = (\S+)\)",
          lambda r: after(claim_row(r, "paper_trials30", "TaDeLL's zero-shot beats", "cartpole").numbers,
                          "TaDeLL − descriptor_ridge ", 3)
          + ["%.4f" % float(after(claim_row(r, "paper_trials30", "TaDeLL's zero-shot beats", "cartpole").robust,
                                  "TaDeLL − ridge ")[0]),
             p2(after(claim_row(r, "paper_trials30", "TaDeLL's zero-shot beats", "cartpole").robust,
                      "TaDeLL − ridge ", 3)[2])]),
    Quote(REPRO, r"its IQM is ahead by (\S+) \(p = (\S+), so \"mixed: mean not shown, robust holds\"\), but the"
                 r" regression wins (\d+)% of the tasks \(P\(TaDeLL > ridge\) = (\S+)\)",
          lambda r: [after(claim_row(r, "paper_trials30", "TaDeLL's zero-shot beats", "bicycle").robust,
                           "TaDeLL − ridge ")[0].lstrip("+"),
                     after(claim_row(r, "paper_trials30", "TaDeLL's zero-shot beats", "bicycle").robust,
                           "TaDeLL − ridge ", 3)[2],
                     "%.0f" % (100 * (1 - r.improvement("paper_trials30/bicycle", "zero_shot", "tadell",
                                                        "descriptor_ridge")["p"])),
                     "%.3f" % r.improvement("paper_trials30/bicycle", "zero_shot", "tadell", "descriptor_ridge")["p"]]),
]


def ahead_trials(r: Results, paper: str, d: str, a: str, b: str) -> str:
    """Trials whose per-trial IQM of a's learning scores is above b's."""
    from tadell_results import task_scores, verdicts
    scores = task_scores.read(r.path("%s/%s" % (paper, d)))
    x, y = (verdicts.per_trial(scores[("learning", "auc", m)]) for m in (a, b))
    return str(sum(1 for t in x if x[t] > y[t]))


def poi_text(r: Results, run: str, phase: str, a: str, b: str) -> List[str]:
    e = r.improvement(run, phase, a, b)
    return ["%.2f" % e["p"], "%.2f" % e["ci"][0], "%.2f" % e["ci"][1]]


QUOTES += [
    Quote(REPRO, r"quadrotor \(7 trials: (\S+), p = (\S+); 30 trials: (\S+), p < 0.001, ahead in every one of the"
                 r" (\d+) trials, P\(TaDeLL > PG-ELLA\) = (\S+) \[(\S+), (\S+)\]\)",
          lambda r: after(claim_row(r, "paper", "TaDeLL's learning", "quadrotor").robust, "TaDeLL − PG-ELLA ", 3)[0::2]
          + after(claim_row(r, "paper_trials30", "TaDeLL's learning", "quadrotor").robust, "TaDeLL − PG-ELLA ")
          + [ahead_trials(r, "paper_trials30", "quadrotor", "tadell", "pg_ella")]
          + poi_text(r, "paper_trials30/quadrotor", "learning", "tadell", "pg_ella")),
    Quote(REPRO, r"on the bicycle neither test shows a difference \(P = (\S+) at 30 trials;",
          lambda r: poi_text(r, "paper_trials30/bicycle", "learning", "tadell", "pg_ella")[:1]),
    Quote(REPRO, r"but the IQMs are within 5% \((\S+) against PG's (\S+)\)",
          lambda r: [after(claim_row(r, "paper", "On the quadrotor", "quadrotor").robust, "difference ")[0],
                     after(claim_row(r, "paper", "On the quadrotor", "quadrotor").robust, "PG after 100 iterations ")[0]]),
    Quote(REPRO, r"\(-0.902 at 10 tasks to -0.525 at 40, p = (\S+); IQM (\S+), p = (\S+)\)",
          lambda r: [after(claim_row(r, "paper", "More training tasks", "quadrotor").numbers, "40 − 10 tasks ", 3)[2]]
          + after(claim_row(r, "paper", "More training tasks", "quadrotor").robust, "40 − 10 tasks ", 3)[0::2]),
    Quote(REPRO, r"by the robust test \(they are even, P = (\S+)\)",
          lambda r: ["%.2f" % r.improvement("paper/sm", "zero_shot", "tadell", "sinapov")["p"]]),
]


from tadell_results import doc_supervised  # noqa: E402  (docs/supervised.md's entries)
TABLES += doc_supervised.TABLES
QUOTES += doc_supervised.QUOTES


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--print", dest="show", action="store_true", help="print what every entry computes")
    ap.add_argument("--doc", help="check only this doc (a path relative to the repository)")
    ap.add_argument("--root", default=REPO, help="the repository whose docs and results/ to read")
    args = ap.parse_args()
    docs = [args.doc] if args.doc else DOCS
    return check(Results(args.root), docs, args.show, TABLES, QUOTES)


if __name__ == "__main__":
    sys.exit(main())
