"""tadell_results.claims and scripts/claims.py: the claim table from summary.json.

The table must equal docs/reproduction.md's, and a few of its rows must equal
an independent recomputation from the CSVs (own reading, own statistics).
"""
import csv
import gzip
import io
import itertools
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
from tadell_results.io import RunDir  # noqa: E402

PAPER = os.path.join(REPO, "results", "paper")
DOC = os.path.join(REPO, "docs", "reproduction.md")
SMOKE = os.environ.get("TADELL_SMOKE_DIR")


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

class PaperTableTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.rows = claims.rows(PAPER)
        cls.runs = {d: Recomputed(os.path.join(PAPER, d)) for d in claims.DOMAINS}

    def test_table_is_the_committed_one(self):
        with open(DOC) as f:
            doc = f.read()
        committed = doc.split(claims.BEGIN, 1)[1].split(claims.END, 1)[0]
        self.assertEqual(claims.render(self.rows), committed)
        self.assertEqual(len(self.rows), 27)

    def test_zero_shot_rows_against_the_csvs(self):
        for d, run in self.runs.items():
            t, p0, s = run.zero_shot("tadell"), run.zero_shot("pg"), run.zero_shot("sinapov")
            _, _, d1 = diff(t, p0)
            _, _, d2 = diff(t, s)
            want = ("zero-shot reward: TaDeLL %s, theta_init %s, Sinapov %s; TaDeLL − theta_init %s; "
                    "TaDeLL − Sinapov %s" % (cell(t), cell(p0), cell(s), d1, d2))
            self.assertEqual(row(self.rows, "TaDeLL's zero-shot", d).numbers, want, d)

    def test_learning_row_against_the_csvs(self):
        run = self.runs["sm"]
        t, e, p = (run.auc("learning", m) for m in ("tadell", "pg_ella", "pg"))
        want = ("mean reward over iterations 0-30: TaDeLL %s, PG-ELLA %s, PG %s; TaDeLL − PG-ELLA %s; "
                "PG-ELLA − PG %s" % (cell(t), cell(e), cell(p), diff(t, e)[2], diff(e, p)[2]))
        self.assertEqual(row(self.rows, "TaDeLL's learning curve", "sm").numbers, want)

    def test_rows_of_statistics_summary_lacks_against_the_csvs(self):
        # Claim 5 pairs a zero-shot reward with a warm-start curve; claim 6
        # pairs study variants: summary.json holds neither test.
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

    def test_paired_rule_is_summary_jsons(self):
        # The paired test claims.py computes itself follows the C++ rules: fed
        # per-trial aucs summed as the C++ sums them (left to right), it
        # reproduces every auc comparison of summary.json bit for bit.
        def seq_mean(v):
            s = 0.0
            for x in v:
                s += x
            return s / len(v)

        run = RunDir(os.path.join(PAPER, "sm"))
        curves = self.runs["sm"].curves
        auc = {key: {r: seq_mean([seq_mean(t[r][i]) for i in sorted(t[r])]) for r in t} for key, t in curves.items()}
        checked = 0
        for want in run.summary.data["comparisons"]:
            if want["statistic"] != "auc":
                continue
            p, a, b = want["phase"], want["a"], want["b"]
            got = claims._paired(p, "auc", a, b, auc[(p, a)], auc[(p, b)])
            self.assertEqual((got.mean, got.se, got.sign_flip_p, got.n, got.wins, got.losses),
                             (want["mean"], want["se"], want["sign_flip_p"], want["n"], want["wins"], want["losses"]))
            checked += 1
        self.assertEqual(checked, 16)

    def test_auc_se_against_the_csvs(self):
        lacking = claims.statistics_summary_lacks(RunDir(os.path.join(PAPER, "bicycle")))
        v = self.runs["bicycle"].auc("warm_start", "tadell")
        self.assertAlmostEqual(lacking.auc_se[("warm_start", "tadell")], se(v), delta=1e-12)


class CliTest(unittest.TestCase):
    def test_check_passes_on_the_committed_report(self):
        p = subprocess.run([sys.executable, os.path.join(REPO, "scripts", "claims.py"), PAPER, "--check", DOC],
                           capture_output=True, text=True)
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
        ok, message = claims.check(PAPER, bad)
        self.assertFalse(ok)
        self.assertIn("does not match", message)


@unittest.skipUnless(SMOKE, "TADELL_SMOKE_DIR is not set")
class SmokeTest(unittest.TestCase):
    """A smoke run laid out as a reproduction (sm and runtime are the same run)."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="tadell-claims-smoke-")
        self.addCleanup(shutil.rmtree, self.tmp)
        for d in ("sm", "runtime"):
            os.symlink(os.path.abspath(SMOKE), os.path.join(self.tmp, d))

    def test_table_of_a_smoke_run(self):
        rows = claims.rows(self.tmp)
        claimed = {r.claim for r in rows}
        for start in ("TaDeLL's learning curve", "TaDeLL's zero-shot", "TaDeLL's per-task runtime",
                      "More descriptor features", "More training tasks"):
            self.assertTrue(any(c.startswith(start) for c in claimed), start)
        run = Recomputed(SMOKE)
        t, p0, s = run.zero_shot("tadell"), run.zero_shot("pg"), run.zero_shot("sinapov")
        want = ("zero-shot reward: TaDeLL %s, theta_init %s, Sinapov %s; TaDeLL − theta_init %s; "
                "TaDeLL − Sinapov %s" % (cell(t), cell(p0), cell(s), diff(t, p0)[2], diff(t, s)[2]))
        self.assertEqual(row(rows, "TaDeLL's zero-shot", "sm").numbers, want)
        v = Recomputed(SMOKE).study("feature_subsets", "m+d+k", "tadell")
        w = Recomputed(SMOKE).study("feature_subsets", "m", "tadell")
        self.assertIn("m+d+k − m %s" % diff(v, w)[2], row(rows, "More descriptor", "sm").numbers)


if __name__ == "__main__":
    unittest.main()
