#!/usr/bin/env python3
"""The claim table of docs/reproduction.md, computed from a reproduction's files.

For every claim of SPEC section 6 it computes, from the long-format files of
RESULTS_DIR/<domain>/ (curves.csv[.gz], zero_shot.csv, studies.csv[.gz]) and
RESULTS_DIR/runtime/runtime.csv, the numbers the report shows: across-trial
mean ± standard error (ddof = 1) of per-trial task means, and for every
difference a paired test across trials (the exact two-sided sign-flip
p-value, all 2^n sign patterns). A claim "holds" when the difference has the
claimed sign and p < 0.05 ("negligible" when it is below 1% of the compared
quantity); "not shown" when it has the claimed sign but p >= 0.05; "does not
hold" when it has the opposite sign (the criteria of the two "about as good /
close" claims are stated in their rows).

  claims.py RESULTS_DIR              print the markdown table
  claims.py RESULTS_DIR --check DOC  exit 1 unless DOC contains the table
                                     between <!-- claims:begin --> and
                                     <!-- claims:end --> exactly

Pure Python 3 standard library (runs with any python3).
"""
import argparse
import csv
import gzip
import io
import itertools
import math
import os
import sys
from collections import defaultdict

DOMAINS = ["sm", "cartpole", "bicycle", "quadrotor"]
ALPHA = 0.05


def open_csv(d, name):
    p = os.path.join(d, name)
    if os.path.exists(p):
        return open(p, newline="")
    if os.path.exists(p + ".gz"):
        return io.TextIOWrapper(gzip.open(p + ".gz"), newline="")
    return None


def mean(v):
    return sum(v) / len(v)


def se(v):
    if len(v) < 2:
        return float("nan")
    m = mean(v)
    return math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1)) / math.sqrt(len(v))


def sign_flip_p(d):
    """Exact two-sided sign-flip p-value of the mean of paired differences."""
    n = len(d)
    obs = abs(sum(d))
    count = 0
    for signs in itertools.product((1, -1), repeat=n):
        if abs(sum(s * x for s, x in zip(signs, d))) >= obs - 1e-12 * max(1.0, obs):
            count += 1
    return count / 2 ** n


def fmt(m, s):
    return "%.3f ± %.3f" % (m, s)


def fmt_p(p):
    return "p = %.3f" % p if p >= 0.001 else "p < 0.001"


def verdict(diff, p, ref=None):
    """`ref`: the size of the compared quantity; a significant difference
    below 1% of it is reported as negligible."""
    if diff > 0 and p < ALPHA:
        if ref is not None and abs(diff) < 0.01 * abs(ref):
            return "holds, but negligible (< 1%)"
        return "holds"
    if diff > 0:
        return "not shown"
    if diff < 0 and p < ALPHA:
        return "does not hold"
    return "does not hold (n.s.)"


class Run:
    """Per-trial means of one domain's files."""

    def __init__(self, d):
        self.dir = d
        # (phase, method) -> trial -> iteration -> [rewards over tasks]
        acc = defaultdict(lambda: defaultdict(lambda: defaultdict(list)))
        f = open_csv(d, "curves.csv")
        if f:
            for r in csv.DictReader(f):
                acc[(r["phase"], r["method"])][int(r["trial"])][int(r["iteration"])].append(float(r["reward"]))
        self.curves = acc
        zs = defaultdict(lambda: defaultdict(list))
        f = open_csv(d, "zero_shot.csv")
        if f:
            for r in csv.DictReader(f):
                zs[r["method"]][int(r["trial"])].append(float(r["reward"]))
        self.zs = zs
        st = defaultdict(lambda: defaultdict(list))
        f = open_csv(d, "studies.csv")
        if f:
            for r in csv.DictReader(f):
                st[(r["study"], r["variant"], r["method"])][int(r["trial"])].append(float(r["reward"]))
        self.studies = st

    def has(self, phase, method):
        return (phase, method) in self.curves

    def auc(self, phase, method):
        """Per trial: the mean over iterations of the task-mean reward."""
        t = self.curves[(phase, method)]
        return [mean([mean(t[r][i]) for i in sorted(t[r])]) for r in sorted(t)]

    def at(self, phase, method, which):
        t = self.curves[(phase, method)]
        out = []
        for r in sorted(t):
            its = sorted(t[r])
            out.append(mean(t[r][its[0] if which == "first" else its[-1]]))
        return out

    def zero_shot(self, method):
        return [mean(self.zs[method][r]) for r in sorted(self.zs[method])]

    def study(self, study, variant, method):
        t = self.studies[(study, variant, method)]
        return [mean(t[r]) for r in sorted(t)]


def diff_cell(a, b):
    d = [x - y for x, y in zip(a, b)]
    p = sign_flip_p(d)
    m, e = mean(d), se(d)
    text = ("%+.3f ± %.3f" % (m, e)) if abs(m) >= 0.001 else ("%+.1e ± %.1e" % (m, e))
    return m, e, p, "%s (%s)" % (text, fmt_p(p))


def rows(results):
    runs = {d: Run(os.path.join(results, d)) for d in DOMAINS if os.path.isdir(os.path.join(results, d))}
    out = []

    def add(claim, fig, domain, numbers, holds):
        out.append((claim, fig, domain, numbers, holds))

    c1 = "TaDeLL's learning curve lies above PG-ELLA's, which lies above single-task PG"
    for d, run in runs.items():
        if not (run.has("learning", "tadell") and run.has("learning", "pg_ella") and run.has("learning", "pg")):
            continue
        t, e, p = run.auc("learning", "tadell"), run.auc("learning", "pg_ella"), run.auc("learning", "pg")
        m1, _, p1, s1 = diff_cell(t, e)
        m2, _, p2, s2 = diff_cell(e, p)
        v1, v2 = verdict(m1, p1, mean(e)), verdict(m2, p2, mean(p))
        add(c1, "1", d, "mean reward over iterations 0-30: TaDeLL %s, PG-ELLA %s, PG %s; TaDeLL − PG-ELLA %s; "
            "PG-ELLA − PG %s" % (fmt(mean(t), se(t)), fmt(mean(e), se(e)), fmt(mean(p), se(p)), s1, s2),
            "TaDeLL > PG-ELLA: %s; PG-ELLA > PG: %s" % (v1, v2))

    c2 = "TaDeLL is close to TaDeMTL (except possibly cart-pole)"
    for d, run in runs.items():
        if not (run.has("learning", "tadell") and run.has("learning", "tademtl")):
            continue
        t, b = run.auc("learning", "tadell"), run.auc("learning", "tademtl")
        m, s, p, cell = diff_cell(t, b)
        close = abs(m) <= 0.05 * abs(mean(b))
        add(c2, "1", d, "TaDeLL %s, TaDeMTL %s; TaDeLL − TaDeMTL %s" % (fmt(mean(t), se(t)), fmt(mean(b), se(b)), cell),
            ("holds" if close else "does not hold") + " (criterion: the difference is at most 5% of TaDeMTL's value)")

    c3 = "TaDeLL's zero-shot policies beat theta_init and Sinapov et al. (most clearly on cart-pole)"
    for d, run in runs.items():
        if not ("tadell" in run.zs and "pg" in run.zs):
            continue
        t, p0 = run.zero_shot("tadell"), run.zero_shot("pg")
        m1, _, p1, s1 = diff_cell(t, p0)
        text = "zero-shot reward: TaDeLL %s, theta_init %s" % (fmt(mean(t), se(t)), fmt(mean(p0), se(p0)))
        holds = "vs theta_init: %s" % verdict(m1, p1, mean(p0))
        if "sinapov" in run.zs:
            s = run.zero_shot("sinapov")
            m2, _, p2, s2 = diff_cell(t, s)
            text += ", Sinapov %s; TaDeLL − theta_init %s; TaDeLL − Sinapov %s" % (fmt(mean(s), se(s)), s1, s2)
            holds += "; vs Sinapov: %s" % verdict(m2, p2, mean(s))
        else:
            text += "; TaDeLL − theta_init %s" % s1
        add(c3, "3a", d, text, holds)

    c4 = "Warm starts from TaDeLL's zero-shot policies learn faster than PG"
    for d, run in runs.items():
        if not (run.has("warm_start", "tadell") and run.has("warm_start", "pg")):
            continue
        t, p = run.auc("warm_start", "tadell"), run.auc("warm_start", "pg")
        tl, pl = run.at("warm_start", "tadell", "last"), run.at("warm_start", "pg", "last")
        m, _, pp, cell = diff_cell(t, p)
        _, _, _, cell_last = diff_cell(tl, pl)
        add(c4, "3b-d, 4", d, "mean warm-start reward over iterations: TaDeLL %s, PG %s; TaDeLL − PG %s; "
            "at the last iteration TaDeLL − PG %s" % (fmt(mean(t), se(t)), fmt(mean(p), se(p)), cell, cell_last),
            verdict(m, pp, mean(p)))

    c5 = "On the quadrotor, TaDeLL's zero-shot policy is about as good as PG trained on the task"
    if "quadrotor" in runs and "tadell" in runs["quadrotor"].zs and runs["quadrotor"].has("warm_start", "pg"):
        run = runs["quadrotor"]
        t, pl = run.zero_shot("tadell"), run.at("warm_start", "pg", "last")
        m, s, p, cell = diff_cell(t, pl)
        trials_ok = sum(1 for x, y in zip(t, pl) if x >= y - 0.05 * abs(y))
        close = m >= -0.05 * abs(mean(pl))
        add(c5, "4", "quadrotor", "TaDeLL zero-shot %s; PG after %d iterations %s; difference %s; within 5%% of PG in %d of %d trials"
            % (fmt(mean(t), se(t)), max(run.curves[("warm_start", "pg")][0]), fmt(mean(pl), se(pl)), cell,
               trials_ok, len(t)),
            ("holds" if close else "does not hold") + " (criterion: mean at most 5% below PG's)")

    c6 = "TaDeLL's per-task runtime is flat in T, Sinapov's grows; ~100x apart at 40 tasks"
    f = open_csv(os.path.join(results, "runtime"), "runtime.csv")
    if f:
        acc = defaultdict(lambda: defaultdict(list))
        for r in csv.DictReader(f):
            acc[r["method"]][int(r["n_tasks"])].append(float(r["seconds_per_task"]))
        if "tadell" in acc and "sinapov" in acc:
            ns = sorted(acc["tadell"])
            lo, hi = ns[0], ns[-1]
            tl, th = mean(acc["tadell"][lo]), mean(acc["tadell"][hi])
            sl, sh = mean(acc["sinapov"][lo]), mean(acc["sinapov"][hi])
            ratio = sh / th
            add(c6, "2", "sm (runtime)", "ms per task at %d → %d tasks: TaDeLL %.2f → %.2f, Sinapov %.1f → %.1f; "
                "Sinapov / TaDeLL at %d tasks: %.0f" % (lo, hi, 1e3 * tl, 1e3 * th, 1e3 * sl, 1e3 * sh, hi, ratio),
                "flat / grows: %s; two orders of magnitude: %s" % (
                    "holds" if th <= 1.25 * tl and sh >= 2 * sl else "does not hold",
                    "holds" if ratio >= 50 else "does not hold (%.0fx)" % ratio))

    c7 = "More descriptor features give better zero-shot policies"
    for d, run in runs.items():
        subsets = sorted({v for (s, v, m) in run.studies if s == "feature_subsets" and m == "tadell"})
        if not subsets:
            continue
        by_size = defaultdict(list)
        for v in subsets:
            by_size[len(v.split("+"))].append(v)
        sizes = sorted(by_size)
        means = {k: mean([mean(run.study("feature_subsets", v, "tadell")) for v in by_size[k]]) for k in sizes}
        full = by_size[sizes[-1]][0]
        fv = run.study("feature_subsets", full, "tadell")
        parts, verdicts = [], []
        for v in by_size[sizes[0]]:
            m, _, p, cell = diff_cell(fv, run.study("feature_subsets", v, "tadell"))
            parts.append("%s − %s %s" % (full, v, cell))
            verdicts.append(verdict(m, p, mean(run.study("feature_subsets", v, "tadell"))))
        monotone = all(means[a] < means[b] for a, b in zip(sizes, sizes[1:]))
        add(c7, "5", d, "TaDeLL zero-shot reward, mean over subsets of 1, 2, 3 features: %s; %s" % (
            ", ".join("%.3f" % means[k] for k in sizes), "; ".join(parts)),
            "monotone in the number of features: %s; all features vs each single one: %s" % (
                "holds" if monotone else "does not hold", ", ".join(verdicts)))

    c8 = "More training tasks give better zero-shot policies"
    for d, run in runs.items():
        ns = sorted({int(v) for (s, v, m) in run.studies if s == "train_tasks" and m == "tadell"})
        if len(ns) < 2:
            continue
        vals = {n: run.study("train_tasks", str(n), "tadell") for n in ns}
        m, _, p, cell = diff_cell(vals[ns[-1]], vals[ns[0]])
        text = "TaDeLL zero-shot reward at %s tasks: %s; %d − %d tasks %s" % (
            ", ".join(str(n) for n in ns), ", ".join("%.3f" % mean(vals[n]) for n in ns), ns[-1], ns[0], cell)
        if all(("train_tasks", str(n), "tademtl") in run.studies for n in ns):
            tm = {n: run.study("train_tasks", str(n), "tademtl") for n in ns}
            text += "; TaDeMTL: %s" % ", ".join("%.3f" % mean(tm[n]) for n in ns)
        add(c8, "6", d, text, verdict(m, p, mean(vals[ns[0]])))

    # Not a claim of the paper: how far the learners are from the model-based reference.
    for d, run in runs.items():
        if run.has("learning", "lqr") and run.has("learning", "tadell") and run.has("learning", "pg"):
            l = run.at("learning", "lqr", "first")
            t, p = run.at("learning", "tadell", "last"), run.at("learning", "pg", "last")
            add("(reference, SPEC 7) LQR controller of each task's linearisation", "1 (dashed)", d,
                "LQR %s; after 30 iterations TaDeLL %s, PG %s" % (fmt(mean(l), se(l)), fmt(mean(t), se(t)),
                                                              fmt(mean(p), se(p))), "—")
    return out


def table(results):
    lines = ["| claim (SPEC 6) | figure | domain | ours (mean ± s.e. over trials; paired sign-flip test) | holds? |",
             "|---|---|---|---|---|"]
    for claim, fig, domain, numbers, holds in rows(results):
        lines.append("| %s | %s | %s | %s | %s |" % (claim, fig, domain, numbers, holds))
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("results")
    ap.add_argument("--check", metavar="DOC")
    args = ap.parse_args()
    t = table(args.results)
    if not args.check:
        sys.stdout.write(t)
        return 0
    doc = open(args.check).read()
    begin, end = "<!-- claims:begin -->\n", "<!-- claims:end -->"
    if begin not in doc or end not in doc:
        print("%s has no claims table markers" % args.check)
        return 1
    current = doc.split(begin, 1)[1].split(end, 1)[0]
    if current != t:
        print("the claims table of %s does not match %s; regenerate it with\n  scripts/claims.py %s"
              % (args.check, args.results, args.results))
        return 1
    print("claims table of %s matches %s (%d rows)" % (args.check, args.results, len(t.splitlines()) - 2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
