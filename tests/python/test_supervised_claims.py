"""tadell_results.supervised_claims: the supervised claims by the shared
verdict rule, on a committed supervised run (results/supervised/school)."""
import json
import math
import os
import sys
import unittest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "scripts"))

from tadell_results import supervised_claims  # noqa: E402

RUN = os.path.join(REPO, "results", "supervised", "school")


@unittest.skipUnless(os.path.exists(os.path.join(RUN, "summary.json")), "no committed school run")
class SchoolTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with open(os.path.join(RUN, "summary.json")) as f:
            cls.summary = json.load(f)

    def run_with(self, metric):
        return supervised_claims.Run(RUN, dict(self.summary, primary_metric=metric))

    def test_per_task_values_average_to_the_summary(self):
        # supervised.csv's per-task values, per trial, average to the
        # summary's per-trial values of the same metric.
        for metric, block in self.summary["metrics"].items():
            values = supervised_claims.task_values(RUN, "zero_shot", metric)
            for method in ("tadell", "pooled"):
                got = [math.fsum(t.values()) / len(t) for _, t in sorted(values[method].items())]
                want = block["zero_shot"][method]["reward"]["values"]
                self.assertEqual(len(got), len(want))
                for g, w in zip(got, want):
                    self.assertAlmostEqual(g, w, delta=1e-12 * max(1.0, abs(w)), msg=(metric, method))

    def test_a_lower_is_better_metric_is_turned(self):
        # With RMSE as the primary metric a positive difference still means
        # "a is better": the cell's mean is minus summary.json's a - b.
        raw = [c for c in self.summary["metrics"]["rmse"]["comparisons"]
               if c["phase"] == "zero_shot" and c["statistic"] == "reward" and (c["a"], c["b"]) == ("tadell", "pooled")]
        self.assertEqual(len(raw), 1)
        cell = supervised_claims.claim(self.run_with("rmse"), "zero_shot", "reward", "tadell", "pooled", "beats")
        self.assertIn("(mean %+.4f," % -raw[0]["mean"], cell)

if __name__ == "__main__":
    unittest.main()
