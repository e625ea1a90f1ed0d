"""scripts/supervised_check/: the independent re-computation behind
check_supervised.py, on its analytic properties (so that an agreement with
the run means something): P4 gives the same predictions as the transformed
model, the unpenalised intercept leaves a column constant within the task
at weight 0, ridge and logistic fits are scikit-learn's, the coupling scale
is the s.d. of the transformed target, and the sign-flip p of a few
differences is the counted share of patterns. Skipped without numpy and
scikit-learn."""
import os
import sys
import unittest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "scripts"))

try:
    import numpy as np
    import sklearn  # noqa: F401
    from supervised_check import baselines, protocol
except ImportError:  # pragma: no cover
    np = None

CFG = {"preprocess": {"features": "standardize", "target": "center"},
       "base": {"beta": 0.1, "c": 1.0, "penalize_intercept": False}}


@unittest.skipIf(np is None, "needs numpy and scikit-learn")
class ProtocolTest(unittest.TestCase):
    def data(self, seed=0, n=40, d=4):
        rng = np.random.default_rng(seed)
        x = rng.normal(3.0, 2.0, (n, d))
        return x, x @ rng.normal(size=d) + 50 + rng.normal(size=n)

    def test_raw_model_predicts_as_the_transformed_model(self):
        x, y = self.data()
        for target in ("center", "standardize", "none"):
            cfg = dict(CFG, preprocess={"features": "standardize", "target": target})
            stats = protocol.fit_stats(cfg, "regression", [(x[:20], y[:20])])
            xt, yt = protocol.transform(stats, x, y, "regression")
            theta = protocol.ridge(xt, yt, 0.1, False)[0]
            raw = protocol.raw_model(stats, theta)
            np.testing.assert_allclose(np.hstack([x, np.ones((40, 1))]) @ raw,
                                       protocol.predictions(stats, xt, theta, "regression"),
                                       rtol=1e-12)

    def test_coupling_scale_is_the_sd_of_the_transformed_target(self):
        x, y = self.data()
        for target, c in (("center", np.std(y)), ("none", np.std(y)), ("standardize", 1.0)):
            cfg = dict(CFG, preprocess={"features": "none", "target": target})
            self.assertAlmostEqual(protocol.fit_stats(cfg, "regression", [(x, y)]).c, c, places=12)

    def test_a_column_constant_within_the_task_gets_weight_zero(self):
        x, y = self.data()
        x[:, 1] = 1.0  # e.g. a single-sex school's gender indicator
        xt = np.hstack([x, np.ones((40, 1))])
        free = protocol.ridge(xt, y, 0.1, False)[0]
        self.assertLess(abs(free[1]), 1e-10)
        penalised = protocol.ridge(xt, y, 0.1, True)[0]
        self.assertGreater(abs(penalised[1]), 1.0)  # a second intercept

    def test_ridge_and_logistic_are_scikit_learns(self):
        from sklearn.linear_model import LogisticRegression, Ridge
        x, y = self.data()
        xt = np.hstack([x, np.ones((40, 1))])
        alpha = protocol.ridge(xt, y, 0.1, False)[0]
        m = Ridge(alpha=40 * 0.1, fit_intercept=True).fit(x, y)
        np.testing.assert_allclose(alpha, np.append(m.coef_, m.intercept_), rtol=1e-9, atol=1e-9)
        labels = (y > np.median(y)).astype(float)
        theta = protocol.logistic(xt, labels, 0.5, False)[0]
        m = LogisticRegression(C=0.5, tol=1e-12, max_iter=1000, solver="newton-cholesky")
        m.fit(x, labels)
        np.testing.assert_allclose(theta, np.append(m.coef_[0], m.intercept_), atol=1e-7)
        grad = protocol.logistic_at(xt, labels, 0.5, False, theta)[0]
        self.assertLess(np.linalg.norm(grad), 1e-12)

    def test_sign_flip_p(self):
        self.assertEqual(baselines.sign_flip_p([1.0] * 6), 2 / 64)
        self.assertEqual(baselines.sign_flip_p([0.0, 0.0]), 1.0)
        # d = (3, -1), |mean| 1: every pattern's |mean| is 1 or 2
        self.assertEqual(baselines.sign_flip_p([3.0, -1.0]), 1.0)
        self.assertEqual(baselines.sign_flip_p([3.0, 1.0, 1.0]), 2 / 8)
        worse = baselines.sanity({"constant": {r: 0.0 for r in range(6)},
                                  "mean": {r: -1.0 - r for r in range(6)},
                                  "pooled": {r: (-1.0) ** r for r in range(6)}})
        self.assertTrue(worse["mean"]["worse"])
        self.assertFalse(worse["pooled"]["worse"])


if __name__ == "__main__":
    unittest.main()
