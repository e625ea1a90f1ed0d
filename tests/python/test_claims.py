"""tadell_results.claims and scripts/claims.py: the claim table from summary.json.

The table must equal docs/reproduction.md's, and a few of its rows must equal
an independent recomputation from the CSVs (own reading, own statistics).

The reproduction is read from TADELL_PAPER_DIR, by default results/paper.
Its tests (PaperTableTest, PaperCliTest) are skipped while its summary.json
files predate the auc cells, per-trial values, zero_shot_vs_trained and
study_comparisons, which the table needs.
"""
import csv
import gzip
import io
import itertools
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
from collections import defaultdict

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "scripts"))

from tadell_results import claims  # noqa: E402
from tadell_results.io import PAPER_DOMAIN_ORDER, Cell, Comparison, RunDir, SummaryFieldMissing  # noqa: E402

PAPER = os.environ.get("TADELL_PAPER_DIR") or os.path.join(REPO, "results", "paper")
# The same protocol at 30 trials: the table's last column.
PAPER30 = os.environ.get("TADELL_PAPER30_DIR") or os.path.join(REPO, "results", "paper_trials30")
DOC = os.path.join(REPO, "docs", "reproduction.md")
SMOKE = os.environ.get("TADELL_SMOKE_DIR")


def paper_lacks_fields():
    """Why PAPER's summaries cannot make the table ("" when they can)."""
    for d in PAPER_DOMAIN_ORDER:
        path = os.path.join(PAPER, d, "summary.json")
        try:
            with open(path) as f:
                s = json.load(f)
        except FileNotFoundError:
            return "%s does not exist" % path
        if "auc" not in s["phases"]["learning"]["tadell"] or "zero_shot_vs_trained" not in s \
                or "study_comparisons" not in s or "values" not in s["zero_shot"]["tadell"]["reward"]:
            return ("%s predates summary.json's auc cells, per-trial values, zero_shot_vs_trained and "
                    "study_comparisons: regenerate %s with the current tadell (or set TADELL_PAPER_DIR to a "
                    "reproduction that has them)" % (path, PAPER))
    return ""


PAPER_LACKS = paper_lacks_fields()


# --- an independent recomputation from the CSVs -----------------------------

def read(d, name):
    p = os.path.join(d, name)
    if os.path.exists(p):
        with open(p, newline="") as f:
            return list(csv.DictReader(f))
    with gzip.open(p + ".gz", "rt", newline="") as f:
        return list(csv.DictReader(io.StringIO(f.read())))


def mean(v):
    return math.fsum(v) / len(v)


def se(v):
    m = mean(v)
    return math.sqrt(math.fsum((x - m) ** 2 for x in v) / (len(v) - 1) / len(v))


def sign_flip_p(d):
    obs = abs(math.fsum(d))
    hits = sum(1 for s in itertools.product((1, -1), repeat=len(d))
               if abs(math.fsum(a * x for a, x in zip(s, d))) >= obs - 1e-12 * max(1.0, obs))
    return hits / 2 ** len(d)


class Recomputed:
    """Per-trial values of one domain's run, straight from its CSVs."""

    def __init__(self, d):
        self.curves = defaultdict(lambda: defaultdict(lambda: defaultdict(list)))
        for r in read(d, "curves.csv"):
            self.curves[(r["phase"], r["method"])][int(r["trial"])][int(r["iteration"])].append(float(r["reward"]))
        self.zs = defaultdict(lambda: defaultdict(list))
        for r in read(d, "zero_shot.csv"):
            self.zs[r["method"]][int(r["trial"])].append(float(r["reward"]))
        self.st = defaultdict(lambda: defaultdict(list))
        for r in read(d, "studies.csv"):
            self.st[(r["study"], r["variant"], r["method"])][int(r["trial"])].append(float(r["reward"]))

    def auc(self, phase, method):
        t = self.curves[(phase, method)]
        return [mean([mean(t[r][i]) for i in t[r]]) for r in sorted(t)]

    def iterations(self, phase, method):
        t = self.curves[(phase, method)]
        return max(max(t[r]) for r in t)

    def last(self, phase, method):
        t = self.curves[(phase, method)]
        return [mean(t[r][max(t[r])]) for r in sorted(t)]

    def zero_shot(self, method):
        return [mean(self.zs[method][r]) for r in sorted(self.zs[method])]

    def study(self, study, variant, method):
        t = self.st[(study, variant, method)]
        return [mean(t[r]) for r in sorted(t)]


def cell(v):
    return "%.3f ± %.3f" % (mean(v), se(v))


def diff(a, b):
    d = [x - y for x, y in zip(a, b)]
    m, e, p = mean(d), se(d), sign_flip_p(d)
    text = ("%+.3f ± %.3f" % (m, e)) if abs(m) >= 0.001 else ("%+.1e ± %.1e" % (m, e))
    return m, p, "%s (%s)" % (text, "p = %.3f" % p if p >= 0.001 else "p < 0.001")


def row(rows, claim_start, domain):
    found = [r for r in rows if r.claim.startswith(claim_start) and r.domain == domain]
    assert len(found) == 1, (claim_start, domain, found)
    return found[0]


# --- the tests ----------------------------------------------------------------

@unittest.skipIf(PAPER_LACKS, PAPER_LACKS)
class PaperTableTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.rows = claims.rows(PAPER)
        cls.runs = {d: Recomputed(os.path.join(PAPER, d)) for d in PAPER_DOMAIN_ORDER}

    def test_table_is_the_committed_one(self):
        with open(DOC) as f:
            doc = f.read()
        committed = doc.split(claims.BEGIN, 1)[1].split(claims.END, 1)[0]
        self.assertEqual(claims.table(PAPER, PAPER30), committed)
        # 27 claims' rows, the long-probe runtime study and the four
        # direct-regression rows
        self.assertEqual(len(self.rows), 32)

    def test_every_row_has_a_30_trial_verdict(self):
        more = claims.rows(PAPER30)
        verdicts = claims.more_trials_verdicts(self.rows, more)
        self.assertEqual(len(verdicts), len(self.rows))
        self.assertTrue(all(verdicts))
        # The 30-trial run is the same protocol with 30 trials.
        for d in PAPER_DOMAIN_ORDER:
            self.assertEqual(RunDir(os.path.join(PAPER30, d)).summary.data["trials"], 30)

    def test_direct_regression_rows_against_the_csvs(self):
        for d, run in self.runs.items():
            t, r = run.zero_shot("tadell"), run.zero_shot("descriptor_ridge")
            want = "zero-shot reward: TaDeLL %s, descriptor_ridge %s; TaDeLL − descriptor_ridge %s" % (
                cell(t), cell(r), diff(t, r)[2])
            self.assertEqual(row(self.rows, "TaDeLL's zero-shot beats a direct", d).numbers, want, d)

    def test_zero_shot_rows_against_the_csvs(self):
        for d, run in self.runs.items():
            t, p0, s = run.zero_shot("tadell"), run.zero_shot("pg"), run.zero_shot("sinapov")
            _, _, d1 = diff(t, p0)
            _, _, d2 = diff(t, s)
            want = ("zero-shot reward: TaDeLL %s, theta_init %s, Sinapov %s; TaDeLL − theta_init %s; "
                    "TaDeLL − Sinapov %s" % (cell(t), cell(p0), cell(s), d1, d2))
            self.assertEqual(row(self.rows, "TaDeLL's zero-shot policies", d).numbers, want, d)

    def test_learning_row_against_the_csvs(self):
        run = self.runs["sm"]
        t, e, p = (run.auc("learning", m) for m in ("tadell", "pg_ella", "pg"))
        want = ("mean reward over iterations 0-30: TaDeLL %s, PG-ELLA %s, PG %s; TaDeLL − PG-ELLA %s; "
                "PG-ELLA − PG %s" % (cell(t), cell(e), cell(p), diff(t, e)[2], diff(e, p)[2]))
        self.assertEqual(row(self.rows, "TaDeLL's learning curve", "sm").numbers, want)

    def test_quadrotor_and_study_rows_against_the_csvs(self):
        # Claim 5 pairs a zero-shot reward with a warm-start curve
        # (zero_shot_vs_trained) and counts trials on the cells' values;
        # claim 6 pairs study variants (study_comparisons).
        q = self.runs["quadrotor"]
        t, pl = q.zero_shot("tadell"), q.last("warm_start", "pg")
        ok = sum(1 for x, y in zip(t, pl) if x >= y - 0.05 * abs(y))
        want = ("TaDeLL zero-shot %s; PG after 100 iterations %s; difference %s; within 5%% of PG in %d of 7 trials"
                % (cell(t), cell(pl), diff(t, pl)[2], ok))
        self.assertEqual(row(self.rows, "On the quadrotor", "quadrotor").numbers, want)

        c = self.runs["cartpole"]
        ns = [10, 20, 30, 40]
        vals = [c.study("train_tasks", str(n), "tadell") for n in ns]
        tm = [c.study("train_tasks", str(n), "tademtl") for n in ns]
        want = ("TaDeLL zero-shot reward at 10, 20, 30, 40 tasks: %s; 40 − 10 tasks %s; TaDeMTL: %s" % (
            ", ".join("%.3f" % mean(v) for v in vals), diff(vals[-1], vals[0])[2],
            ", ".join("%.3f" % mean(v) for v in tm)))
        self.assertEqual(row(self.rows, "More training tasks", "cartpole").numbers, want)

    def test_auc_cell_against_the_csvs(self):
        # The table's auc numbers are phases.<phase>.<method>.auc: its values
        # are the per-trial means over iterations of curves.csv.
        v = self.runs["bicycle"].auc("warm_start", "tadell")
        got = RunDir(os.path.join(PAPER, "bicycle")).summary.curve("warm_start", "tadell").auc
        self.assertEqual(got.n, 7)
        for g, w in zip(got.values, v):
            self.assertAlmostEqual(g, w, delta=1e-12 * abs(w))
        self.assertAlmostEqual(got.mean, mean(v), delta=1e-12)
        self.assertAlmostEqual(got.se, se(v), delta=1e-12)


def iqm(v):
    """The mean of the middle half: without floor(n/4) sorted values at each end."""
    s = sorted(v)
    cut = len(s) // 4
    return math.fsum(s[cut:len(s) - cut]) / (len(s) - 2 * cut)


@unittest.skipIf(PAPER_LACKS, PAPER_LACKS)
class RobustColumnTest(unittest.TestCase):
    """The robust tests of the claim table against an independent
    recomputation from curves.csv and zero_shot.csv (own reading, own IQM,
    own exact sign-flip enumeration)."""

    @classmethod
    def setUpClass(cls):
        cls.rows = claims.rows(PAPER)

    def per_trial_iqm(self, d, phase, method):
        if phase == "zero_shot":
            by = defaultdict(list)
            for r in read(os.path.join(PAPER, d), "zero_shot.csv"):
                if r["method"] == method:
                    by[int(r["trial"])].append(float(r["reward"]))
            return [iqm(by[t]) for t in sorted(by)]
        curves = defaultdict(lambda: defaultdict(list))
        for r in read(os.path.join(PAPER, d), "curves.csv"):
            if r["phase"] == phase and r["method"] == method:
                curves[int(r["trial"])][int(r["task"])].append(float(r["reward"]))
        return [iqm([mean(x) for x in curves[t].values()]) for t in sorted(curves)]

    def robust_text(self, a, b):
        dd = [x - y for x, y in zip(a, b)]
        m, e, p = mean(dd), se(dd), sign_flip_p(dd)
        text = ("%+.3f ± %.3f" % (m, e)) if abs(m) >= 0.001 else ("%+.1e ± %.1e" % (m, e))
        return m, p, "%s (%s)" % (text, "p = %.3f" % p if p >= 0.001 else "p < 0.001")

    def test_learning_rows(self):
        for d in ("quadrotor", "bicycle"):
            t, e = (self.per_trial_iqm(d, "learning", m) for m in ("tadell", "pg_ella"))
            m, p, text = self.robust_text(t, e)
            r = row(self.rows, "TaDeLL's learning curve", d)
            self.assertTrue(r.robust.startswith("TaDeLL − PG-ELLA %s, P = " % text), (d, r.robust))
            run = Recomputed(os.path.join(PAPER, d))
            mean_d, mean_p, _ = diff(run.auc("learning", "tadell"), run.auc("learning", "pg_ella"))

            def outcome(x, q):
                return "not shown" if q >= 0.05 else "holds" if x > 0 else "does not hold"
            a, b = outcome(mean_d, mean_p), outcome(m, p)
            verdict = a if a == b else "mixed: mean %s, robust %s" % (a, b)
            self.assertTrue(r.holds.startswith("TaDeLL > PG-ELLA: %s;" % verdict), (d, r.holds))

    def test_zero_shot_row(self):
        t, s = (self.per_trial_iqm("sm", "zero_shot", m) for m in ("tadell", "sinapov"))
        text = self.robust_text(t, s)[2]
        self.assertIn("; TaDeLL − Sinapov %s, P = 0.56 [0.46, 0.66]" % text, row(self.rows, "TaDeLL's zero-shot policies",
                                                                              "sm").robust)


class VerdictRuleTest(unittest.TestCase):
    """docs/reproduction.md, "Verdicts: the rule"."""

    def test_outcomes_and_their_combination(self):
        from tadell_results import verdicts as v
        self.assertEqual(v.beats(0.1, 0.01, 0.2, 0.02), "holds")
        self.assertEqual(v.beats(-0.1, 0.01, -0.2, 0.02), "does not hold")
        self.assertEqual(v.beats(0.1, 0.2, -0.2, 0.9), "not shown")
        self.assertEqual(v.beats(-0.1, 0.5, 0.2, 0.016), "mixed: mean not shown, robust holds")
        self.assertEqual(v.beats(-0.1, 0.01, 0.2, 0.016), "mixed: mean does not hold, robust holds")
        self.assertEqual(v.beats(0.001, 0.01, 0.2, 0.016, ref=1.0), "holds, but negligible (< 1%)")
        self.assertEqual(v.beats(0.1, 0.05, 0.1, 0.049), "mixed: mean not shown, robust holds")
        self.assertEqual(v.beats(0.1, math.nan, 0.1, 0.01), "mixed: mean not shown, robust holds")
        self.assertEqual(v.criterion(True, False), "mixed: mean holds, robust does not hold")
        self.assertEqual(v.close_outcome(0.01, 0.5), "holds")
        self.assertEqual(v.close_outcome(0.03, 0.01), "does not hold")
        self.assertEqual(v.close_outcome(0.01, 0.01), "not shown")

    def test_iqm_is_scipy_trim_mean(self):
        from tadell_results import verdicts as v
        x = [5.0, -100.0, 1.0, 2.0, 3.0, 4.0, 1e6]  # n = 7: one value cut at each end
        self.assertEqual(v.iqm(x), iqm(x))
        self.assertEqual(v.iqm(x), (1.0 + 2.0 + 3.0 + 4.0 + 5.0) / 5)


@unittest.skipIf(PAPER_LACKS, PAPER_LACKS)
class TaskScoresTest(unittest.TestCase):
    """results/paper_trials30/*/task_scores.csv.gz, the per-task scores the
    30-trial robust tests read (its curves are not committed): per trial
    they average to summary.json's auc and study values, and their first 7
    trials are the 7-trial runs' scores, value for value."""

    def test_the_robust_test_draws_the_mean_tests_sign_patterns(self):
        # Beyond 20 trials the sign-flip test is Monte Carlo: run on the
        # per-trial means instead of the IQMs, the robust test's code and
        # stream give summary.json's own p exactly.
        from tadell_results import task_scores, verdicts
        run = os.path.join(PAPER30, "quadrotor")
        s, scores = RunDir(run).summary, task_scores.read(run)
        for a, b in (("tadell", "pg_ella"), ("pg_ella", "pg")):
            t = verdicts.robust_test(scores[("learning", "auc", a)], scores[("learning", "auc", b)], 1, "learning",
                                     "auc", (a, b), s.stored_swapped("learning", "auc", a, b),
                                     aggregate=lambda x: math.fsum(x) / len(x))
            c = s.comparison("learning", "auc", a, b)
            self.assertEqual(t.p, c.sign_flip_p, (a, b))
            self.assertAlmostEqual(t.mean, c.mean, delta=1e-12)

    def test_against_the_summaries_and_the_7_trial_curves(self):
        from tadell_results import task_scores
        for d in PAPER_DOMAIN_ORDER:
            run30 = os.path.join(PAPER30, d)
            scores = task_scores.read(run30)
            self.assertTrue(os.path.exists(os.path.join(run30, task_scores.FILE)))
            s = RunDir(run30).summary
            checked = 0
            for (phase, statistic, name), trials in scores.items():
                if statistic == "auc":
                    cell = s.curve(phase, name).auc
                elif "/" in phase and statistic == "reward":
                    study, method = phase.split("/")
                    cell = s.study(study)[name][method]
                else:
                    continue
                got = [math.fsum(trials[t].values()) / len(trials[t]) for t in sorted(trials)]
                self.assertEqual(len(got), 30, (d, phase, name))
                for g, w in zip(got, cell.values):
                    self.assertAlmostEqual(g, w, delta=1e-12 * max(1.0, abs(w)), msg=(d, phase, name))
                checked += 1
            self.assertGreater(checked, 10, d)
            seven = task_scores.from_curves_and_studies(os.path.join(PAPER, d))
            self.assertEqual(set(seven), {k for k in scores if k[0] != "zero_shot"}, d)
            for key, trials in seven.items():
                self.assertEqual(trials, {t: scores[key][t] for t in range(7)}, (d, key))


class Within5PctTest(unittest.TestCase):
    """The one count claims.py makes: on the per-trial values of the cells
    the comparison pairs."""

    def pair(self, n):
        return Comparison("zero_shot_vs_trained", "reward-last", "tadell", "pg", n, 0.0, 0.0, 1.0)

    def test_count(self):
        z = Cell(0, 0, 3, stored_values=(-1.04, -1.06, -0.5))
        t = Cell(0, 0, 3, stored_values=(-1.0, -1.0, -1.0))
        self.assertEqual(claims.within_5pct_count(z, t, self.pair(3)), 2)

    def test_values_that_do_not_pair(self):
        z = Cell(0, 0, 3, stored_values=(-1.0, -1.0, -1.0))
        t = Cell(0, 0, 2, stored_values=(-1.0, -1.0))
        with self.assertRaises(ValueError):
            claims.within_5pct_count(z, t, self.pair(2))


@unittest.skipIf(PAPER_LACKS, PAPER_LACKS)
class PaperCliTest(unittest.TestCase):
    def test_check_passes_on_the_committed_report(self):
        p = subprocess.run([sys.executable, os.path.join(REPO, "scripts", "claims.py"), PAPER, "--more", PAPER30,
                            "--check", DOC], capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        self.assertIn("matches", p.stdout)

    def test_check_fails_on_a_changed_report(self):
        with open(DOC) as f:
            doc = f.read()
        tmp = tempfile.mkdtemp(prefix="tadell-claims-test-")
        self.addCleanup(shutil.rmtree, tmp)
        bad = os.path.join(tmp, "reproduction.md")
        with open(bad, "w") as f:
            f.write(doc.replace("p = 0.016", "p = 0.017", 1))
        ok, message = claims.check(PAPER, bad, PAPER30)
        self.assertFalse(ok)
        self.assertIn("does not match", message)


@unittest.skipUnless(SMOKE, "TADELL_SMOKE_DIR is not set")
class SmokeTest(unittest.TestCase):
    """A smoke run laid out as a reproduction (sm, quadrotor and runtime are
    the same run)."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="tadell-claims-smoke-")
        self.addCleanup(shutil.rmtree, self.tmp)
        for d in ("sm", "quadrotor", "runtime"):
            os.symlink(os.path.abspath(SMOKE), os.path.join(self.tmp, d))

    def test_table_of_a_smoke_run(self):
        rows = claims.rows(self.tmp)
        claimed = {r.claim for r in rows}
        for start in ("TaDeLL's learning curve", "TaDeLL's zero-shot", "On the quadrotor",
                      "TaDeLL's per-task runtime", "More descriptor features", "More training tasks"):
            self.assertTrue(any(c.startswith(start) for c in claimed), start)
        run = Recomputed(SMOKE)
        t, p0, s = run.zero_shot("tadell"), run.zero_shot("pg"), run.zero_shot("sinapov")
        want = ("zero-shot reward: TaDeLL %s, theta_init %s, Sinapov %s; TaDeLL − theta_init %s; "
                "TaDeLL − Sinapov %s" % (cell(t), cell(p0), cell(s), diff(t, p0)[2], diff(t, s)[2]))
        self.assertEqual(row(rows, "TaDeLL's zero-shot policies", "sm").numbers, want)
        v = run.study("feature_subsets", "m+d+k", "tadell")
        w = run.study("feature_subsets", "m", "tadell")
        self.assertIn("m+d+k − m %s" % diff(v, w)[2], row(rows, "More descriptor", "sm").numbers)

    def test_auc_and_trained_pg_rows_against_the_csvs(self):
        rows = claims.rows(self.tmp)
        run = Recomputed(SMOKE)
        t, p = run.auc("warm_start", "tadell"), run.auc("warm_start", "pg")
        self.assertTrue(row(rows, "Warm starts", "sm").numbers.startswith(
            "mean warm-start reward over iterations: TaDeLL %s, PG %s; TaDeLL − PG %s;"
            % (cell(t), cell(p), diff(t, p)[2])))
        z, pl = run.zero_shot("tadell"), run.last("warm_start", "pg")
        ok = sum(1 for x, y in zip(z, pl) if x >= y - 0.05 * abs(y))
        want = ("TaDeLL zero-shot %s; PG after %d iterations %s; difference %s; within 5%% of PG in %d of %d trials"
                % (cell(z), run.iterations("warm_start", "pg"), cell(pl), diff(z, pl)[2], ok, len(z)))
        self.assertEqual(row(rows, "On the quadrotor", "quadrotor").numbers, want)

    def without(self, strip):
        """The layout of setUp with quadrotor/ a copy of the smoke run whose
        summary.json went through strip(summary)."""
        q = os.path.join(self.tmp, "quadrotor")
        os.remove(q)
        os.mkdir(q)
        for name in os.listdir(SMOKE):
            if name != "summary.json":
                os.symlink(os.path.join(os.path.abspath(SMOKE), name), os.path.join(q, name))
        with open(os.path.join(SMOKE, "summary.json")) as f:
            summary = json.load(f)
        strip(summary)
        with open(os.path.join(q, "summary.json"), "w") as f:
            json.dump(summary, f)
        return os.path.join(q, "summary.json")

    def test_a_summary_without_a_field_is_an_error(self):
        cases = [
            ("phases.learning.tadell.auc", lambda s: s["phases"]["learning"]["tadell"].pop("auc")),
            ("zero_shot_vs_trained", lambda s: s.pop("zero_shot_vs_trained")),
            ("zero_shot.tadell.reward.values", lambda s: s["zero_shot"]["tadell"]["reward"].pop("values")),
            ("phases.warm_start.pg.last.values", lambda s: s["phases"]["warm_start"]["pg"]["last"].pop("values")),
            ("study_comparisons", lambda s: s.pop("study_comparisons")),
        ]
        for field, strip in cases:
            with self.subTest(field=field):
                self.setUp()
                path = self.without(strip)
                with self.assertRaises(SummaryFieldMissing) as cm:
                    claims.rows(self.tmp)
                self.assertEqual((cm.exception.source, cm.exception.field), (path, field))

    def test_cli_names_the_missing_field(self):
        path = self.without(lambda s: s.pop("study_comparisons"))
        p = subprocess.run([sys.executable, os.path.join(REPO, "scripts", "claims.py"), self.tmp],
                           capture_output=True, text=True)
        self.assertEqual(p.returncode, 1)
        self.assertEqual(p.stdout, "")
        self.assertNotIn("Traceback", p.stderr)
        self.assertIn("%s has no `study_comparisons`: the run predates" % path, p.stderr)


if __name__ == "__main__":
    unittest.main()
