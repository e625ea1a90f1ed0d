"""tadell_results.io: the one reader of a run directory.

SummaryTest reads results/paper/sm/summary.json only for fields every
summary.json has; the fields added later (auc cells, per-trial values,
zero_shot_vs_trained, study_comparisons) are tested on a smoke run
(TADELL_SMOKE_DIR), and their absence on a summary.json written without
them.
"""
import csv
import gzip
import json
import math
import os
import shutil
import sys
import tempfile
import unittest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "scripts"))

from tadell_results import io as rio  # noqa: E402

PAPER = os.path.join(REPO, "results", "paper")
SMOKE = os.environ.get("TADELL_SMOKE_DIR")


class CsvTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="tadell-io-test-")
        self.addCleanup(shutil.rmtree, self.tmp)

    def test_csv_and_csv_gz_read_identically(self):
        # The committed curves.csv.gz, and the same bytes uncompressed.
        gz = os.path.join(self.tmp, "gz")
        plain = os.path.join(self.tmp, "plain")
        os.makedirs(gz)
        os.makedirs(plain)
        shutil.copy(os.path.join(PAPER, "sm", "curves.csv.gz"), gz)
        with gzip.open(os.path.join(gz, "curves.csv.gz"), "rb") as f, \
                open(os.path.join(plain, "curves.csv"), "wb") as g:
            g.write(f.read())
        a, b = rio.read_csv(plain, "curves"), rio.read_csv(gz, "curves")
        self.assertEqual(a, b)
        self.assertEqual(len(a), 87360)  # 78680, and descriptor_ridge's warm starts: 7 x 40 x 31
        self.assertEqual(list(a[0]), ["phase", "method", "trial", "task", "iteration", "reward"])

    def test_rows_are_the_csv_modules_rows(self):
        path = os.path.join(PAPER, "sm", "zero_shot.csv")
        with open(path, newline="") as f:
            want = list(csv.DictReader(f))
        self.assertEqual(rio.read_csv(os.path.join(PAPER, "sm"), "zero_shot"), want)

    def test_plain_csv_wins_over_gz_and_missing_is_none(self):
        with open(os.path.join(self.tmp, "x.csv"), "w") as f:
            f.write("a,b\n1,2\n")
        with gzip.open(os.path.join(self.tmp, "x.csv.gz"), "wt") as f:
            f.write("a,b\n3,4\n")
        self.assertEqual(rio.read_csv(self.tmp, "x"), [{"a": "1", "b": "2"}])
        self.assertIsNone(rio.read_csv(self.tmp, "absent"))
        self.assertIsNone(rio.read_json(os.path.join(self.tmp, "absent.json")))


class SummaryTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.sm = rio.RunDir(os.path.join(PAPER, "sm"))
        with open(os.path.join(PAPER, "sm", "summary.json")) as f:
            cls.raw = json.load(f)

    def test_curve_is_summary_json(self):
        c = self.sm.summary.curve("learning", "tadell")
        raw = self.raw["phases"]["learning"]["tadell"]
        self.assertEqual(c.iterations, 30)
        self.assertEqual(c.mean, raw["curve"]["mean"])
        self.assertEqual(c.se, raw["curve"]["se"])
        self.assertEqual(c.first.mean, raw["first"]["mean"])
        self.assertEqual(c.last.ci, tuple(raw["last"]["ci"]))
        self.assertIsNone(self.sm.summary.curve("warm_start", "pg_ella"))  # no zero-shot policy

    def test_comparison_in_either_order(self):
        stored = [c for c in self.raw["comparisons"]
                  if (c["phase"], c["statistic"], c["a"], c["b"]) == ("learning", "auc", "pg", "tadell")][0]
        ab = self.sm.summary.comparison("learning", "auc", "pg", "tadell")
        ba = self.sm.summary.comparison("learning", "auc", "tadell", "pg")
        self.assertEqual(ab.mean, stored["mean"])
        self.assertEqual(ba.mean, -stored["mean"])
        self.assertEqual((ba.a, ba.b), ("tadell", "pg"))
        self.assertEqual((ba.se, ba.sign_flip_p, ba.n), (stored["se"], stored["sign_flip_p"], 7))
        self.assertEqual((ba.wins, ba.losses), (stored["losses"], stored["wins"]))
        self.assertIsNone(self.sm.summary.comparison("learning", "auc", "pg", "nobody"))

    def test_zero_shot_and_studies(self):
        zs = self.sm.summary.zero_shot("jumpstart")
        self.assertEqual(zs["tadell"].mean, self.raw["zero_shot"]["tadell"]["jumpstart"]["mean"])
        self.assertEqual(zs["pg"].mean, 0.0)  # pg is theta_init
        st = self.sm.summary.study("train_tasks")
        self.assertEqual(sorted(st, key=int), ["10", "20", "30", "40"])
        self.assertEqual(st["10"]["tademtl"].se, self.raw["studies"]["train_tasks"]["10"]["tademtl"]["reward"]["se"])
        self.assertTrue(math.isnan(st["10"]["tademtl"].ci[0]))  # studies hold no interval

    def test_null_reads_as_nan(self):
        c = rio.Cell.from_json({"mean": -1.5, "se": None, "n": 1, "ci": [None, None]})
        self.assertEqual(c.mean, -1.5)
        self.assertTrue(math.isnan(c.se) and math.isnan(c.ci[0]) and math.isnan(c.ci[1]))

    def test_runtime_from_meta(self):
        rt = rio.RunDir(os.path.join(PAPER, "runtime")).runtime
        self.assertEqual(sorted(rt.per_task), ["sinapov", "tadell"])
        self.assertEqual(sorted(rt.per_task["tadell"]), [5, 10, 20, 30, 40])
        for n, ratio in rt.sinapov_over_tadell.items():
            self.assertAlmostEqual(ratio, rt.per_task["sinapov"][n].mean / rt.per_task["tadell"][n].mean, places=12)
        self.assertIsNone(self.sm.runtime)  # sm has no runtime study

    def test_run_dirs(self):
        self.assertFalse(rio.is_run_dir(PAPER))
        self.assertEqual([os.path.basename(d) for d in rio.run_subdirs(PAPER)],
                         ["bicycle", "cartpole", "quadrotor", "runtime", "runtime_long", "sm"])
        with self.assertRaises(FileNotFoundError):
            rio.RunDir(PAPER)


def minimal_old_summary():
    """A summary.json as a tadell that predates the auc cells, per-trial
    values and the two added lists of paired tests wrote it."""
    cell = {"mean": -1.0, "se": 0.1, "n": 2, "ci": [-1.1, -0.9]}
    curve = {"mean": [-1.0, -0.9], "se": [0.1, 0.1], "ci_lo": [-1.1, -1.0], "ci_hi": [-0.9, -0.8]}
    return {"name": "old", "domain": "sm", "trials": 2,
            "phases": {"learning": {"pg": {"iterations": 1, "first": cell, "last": cell, "curve": curve}},
                       "warm_start": {"pg": {"iterations": 1, "first": cell, "last": cell, "curve": curve}}},
            "zero_shot": {"pg": {"reward": cell, "jumpstart": cell}},
            "comparisons": [],
            "studies": {"train_tasks": {"2": {"tadell": {"reward": {"mean": -1.0, "se": 0.1, "n": 2}}}}}}


class MissingFieldTest(unittest.TestCase):
    """A summary.json that predates a field reads, and asking for the field
    raises SummaryFieldMissing naming it; nothing is recomputed instead."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="tadell-io-old-")
        self.addCleanup(shutil.rmtree, self.tmp)
        with open(os.path.join(self.tmp, "summary.json"), "w") as f:
            json.dump(minimal_old_summary(), f)
        self.summary = rio.RunDir(self.tmp).summary

    def assertMissing(self, field, get):
        with self.assertRaises(rio.SummaryFieldMissing) as cm:
            get()
        self.assertEqual(cm.exception.field, field)
        message = str(cm.exception)
        self.assertIn(os.path.join(self.tmp, "summary.json"), message)
        self.assertIn("`%s`" % field, message)
        self.assertIn("predates", message)

    def test_the_old_fields_read(self):
        c = self.summary.curve("learning", "pg")
        self.assertEqual((c.first.mean, c.last.se, c.mean), (-1.0, 0.1, [-1.0, -0.9]))
        self.assertEqual(self.summary.zero_shot()["pg"].ci, (-1.1, -0.9))

    def test_missing_auc(self):
        self.assertMissing("phases.learning.pg.auc", lambda: self.summary.curve("learning", "pg").auc)
        self.assertMissing("phases.warm_start.pg.auc", lambda: self.summary.phase("warm_start")["pg"].auc)

    def test_missing_values(self):
        self.assertMissing("phases.warm_start.pg.last.values", lambda: self.summary.curve("warm_start", "pg").last.values)
        self.assertMissing("zero_shot.pg.reward.values", lambda: self.summary.zero_shot("reward")["pg"].values)
        self.assertMissing("studies.train_tasks.2.tadell.reward.values",
                           lambda: self.summary.study("train_tasks")["2"]["tadell"].values)

    def test_missing_lists(self):
        self.assertMissing("zero_shot_vs_trained", lambda: self.summary.zero_shot_vs_trained("pg"))
        self.assertMissing("study_comparisons", lambda: self.summary.study_comparison("train_tasks", "tadell", "2", "4"))


@unittest.skipUnless(SMOKE, "TADELL_SMOKE_DIR is not set")
class NewFieldsTest(unittest.TestCase):
    """The fields summary.json gained, as the views read them (a smoke run)."""

    @classmethod
    def setUpClass(cls):
        cls.smoke = rio.RunDir(SMOKE)
        with open(os.path.join(SMOKE, "summary.json")) as f:
            cls.raw = json.load(f)

    def test_auc_cell_and_values(self):
        for phase, methods in self.raw["phases"].items():
            for method, raw in methods.items():
                c = self.smoke.summary.curve(phase, method)
                for got, want in ((c.auc, raw["auc"]), (c.first, raw["first"]), (c.last, raw["last"])):
                    self.assertEqual((got.mean, got.se, got.n, got.ci), (want["mean"], want["se"], want["n"],
                                                                         tuple(want["ci"])), (phase, method))
                    self.assertEqual(got.values, want["values"], (phase, method))
                    self.assertEqual(len(got.values), self.smoke.summary.trials)

    def test_zero_shot_and_study_values(self):
        for m, raw in self.raw["zero_shot"].items():
            for stat in ("reward", "jumpstart"):
                self.assertEqual(self.smoke.summary.zero_shot(stat)[m].values, raw[stat]["values"])
        st = self.smoke.summary.study("feature_subsets", "jumpstart")
        self.assertEqual(st["m+k"]["tadell"].values,
                         self.raw["studies"]["feature_subsets"]["m+k"]["tadell"]["jumpstart"]["values"])

    def test_zero_shot_vs_trained(self):
        stored = self.raw["zero_shot_vs_trained"]
        self.assertEqual(sorted(e["a"] for e in stored), sorted(self.raw["zero_shot"]))
        for e in stored:
            c = self.smoke.summary.zero_shot_vs_trained(e["a"])
            self.assertEqual((c.phase, c.statistic, c.a, c.b), ("zero_shot_vs_trained", "reward-last", e["a"], "pg"))
            self.assertEqual((c.n, c.mean, c.se, c.sign_flip_p, c.wins, c.losses),
                             (e["n"], e["mean"], e["se"], e["sign_flip_p"], e["wins"], e["losses"]))
        self.assertIsNone(self.smoke.summary.zero_shot_vs_trained("nobody"))

    def test_study_comparisons_in_either_order(self):
        stored = self.raw["study_comparisons"]
        self.assertTrue(stored)
        for e in stored:
            ab = self.smoke.summary.study_comparison(e["study"], e["method"], e["a"], e["b"])
            ba = self.smoke.summary.study_comparison(e["study"], e["method"], e["b"], e["a"])
            self.assertEqual((ab.mean, ab.se, ab.sign_flip_p, ab.wins), (e["mean"], e["se"], e["sign_flip_p"],
                                                                         e["wins"]))
            self.assertEqual((ba.a, ba.b, ba.mean, ba.wins, ba.losses), (e["b"], e["a"], -e["mean"], e["losses"],
                                                                         e["wins"]))
        self.assertIsNone(self.smoke.summary.study_comparison("train_tasks", "tadell", "2", "99"))


@unittest.skipUnless(SMOKE, "TADELL_SMOKE_DIR is not set")
class SmokeTest(unittest.TestCase):
    def test_every_csv_of_a_smoke_run(self):
        run = rio.RunDir(SMOKE)
        for name in ("curves", "zero_shot", "studies", "policies", "runtime", "tasks", "sessions"):
            with open(os.path.join(SMOKE, name + ".csv"), newline="") as f:
                self.assertEqual(run.rows(name), list(csv.DictReader(f)), name)
        self.assertEqual(run.name, "smoke")
        self.assertEqual(sorted(run.runtime.per_task["tadell"]), [2, 4])


if __name__ == "__main__":
    unittest.main()
