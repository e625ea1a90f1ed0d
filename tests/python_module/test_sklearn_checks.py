"""scikit-learn's own estimator checks on every estimator of tadell.supervised.

Every check that sklearn.utils.estimator_checks generates for an estimator
(check_estimator(generate_only=True)) is run. The checks a multi-task
estimator cannot pass are listed in one place, with the reason, in the
estimators' `_xfail_checks` tag (tadell/_supervised_learners.py:
XFAIL_CHECKS); each of those is run too and must fail (a listed check that
passes is an error here, so the list cannot go stale). Nothing else is
skipped. Then the same invariants through the multi-task layout of a
DataFrame: clone, Pipeline, cross_val_score with GroupKFold (held-out tasks
are zero-shot), GridSearchCV, and a scikit-learn tool that cannot work
raising rather than scoring NaN.

The multi-task estimators see the checks' X with column 0 as the task label,
which TaDeLL and TaDeMTL also take as the task's descriptor (so it is equal
on a task's rows): in those data nearly every row is a task of its own, so
their scores are not judged (the poor_score tag).

    PYTHONPATH=build/python /usr/bin/python3 tests/python_module/test_sklearn_checks.py
"""

import unittest
import warnings

import numpy as np
import pandas as pd
from sklearn.base import clone, is_classifier, is_regressor
from sklearn.exceptions import SkipTestWarning
from sklearn.model_selection import (GridSearchCV, GroupKFold, RandomizedSearchCV,
                                     cross_val_score)
from sklearn.pipeline import make_pipeline
from sklearn.utils.estimator_checks import check_estimator

from tadell import supervised as sup

DESCRIPTORS = {"TaDeLLRegressor", "TaDeLLClassifier", "TaDeMtlRegressor", "TaDeMtlClassifier"}
ESTIMATORS = [
    sup.SingleTaskRegressor(), sup.SingleTaskClassifier(),
    *[getattr(sup, name)(descriptor_columns=[0] if name in DESCRIPTORS else None, k=2)
      for name in ["EllaRegressor", "EllaClassifier", "TaDeLLRegressor", "TaDeLLClassifier",
                   "GoMtlRegressor", "GoMtlClassifier", "TaDeMtlRegressor", "TaDeMtlClassifier"]],
]


def check_name(check):
    f = check.func if hasattr(check, "func") else check
    f = getattr(f, "__wrapped__", f)
    return getattr(f, "func", f).__name__


def run_checks(estimator):
    """{check name: 'pass' | 'xfail'}; AssertionError naming every check that went wrong."""
    xfail = estimator._get_tags()["_xfail_checks"] or {}
    outcome, errors = {}, []
    for est, check in check_estimator(estimator, generate_only=True):
        name = check_name(check)
        inner = getattr(check.func, "__wrapped__", check.func)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            try:
                inner(*check.args, est, **check.keywords)
                ok = True
            except SkipTestWarning:
                ok = True
            except Exception as e:  # noqa: BLE001 (any failure of a check counts)
                ok, error = False, e
        if name in xfail:
            if ok:
                errors.append(f"{name}: listed in _xfail_checks ({xfail[name]}) but passes")
            outcome[name] = "xfail"
        elif ok:
            outcome.setdefault(name, "pass")
        else:
            errors.append(f"{name}: {type(error).__name__}: {error}")
            outcome[name] = "fail"
    if errors:
        raise AssertionError(f"{type(estimator).__name__}:\n  " + "\n  ".join(errors))
    return outcome


class EstimatorChecks(unittest.TestCase):
    def test_every_estimator_passes_the_checks(self):
        self.assertEqual(len(ESTIMATORS), len([n for n in sup.__all__ if n.endswith(
            ("Regressor", "Classifier"))]), "a new estimator needs its checks here")
        for est in ESTIMATORS:
            with self.subTest(type(est).__name__):
                outcome = run_checks(est)
                self.assertGreaterEqual(list(outcome.values()).count("pass"), 30, outcome)
                self.assertTrue(is_regressor(est) or is_classifier(est))


def schools(n_tasks=12, rows=30, seed=0):
    """A small multi-task regression DataFrame: each task's weights are a linear function
    of its 2-entry descriptor, and its intercept the same (so a 3-column basis, with the
    centred target's per-task offset, is enough)."""
    rng = np.random.default_rng(seed)
    frames = []
    for t in range(n_tasks):
        m = rng.normal(size=2)
        w = np.array([1.0, -1.0, 0.5]) * m[0] + np.array([0.5, 1.0, 0.0]) * m[1]
        X = rng.normal(size=(rows, 3))
        y = X @ w + 2.0 + 0.1 * rng.normal(size=rows)
        frames.append(pd.DataFrame({"school": f"s{t}", "m1": m[0], "m2": m[1],
                                    "x1": X[:, 0], "x2": X[:, 1], "x3": X[:, 2], "y": y}))
    df = pd.concat(frames, ignore_index=True)
    return df.drop(columns="y"), df["y"]


class Layout(unittest.TestCase):
    def est(self, **kw):
        return sup.TaDeLLRegressor(k=3, mu=0.01, task_column="school",
                                   descriptor_columns=["m1", "m2"], **kw)

    def test_pipeline_clone_and_group_kfold_zero_shot(self):
        X, y = schools()
        est = self.est().fit(X, y)
        self.assertEqual(list(est.feature_names_in_), list(X.columns))
        self.assertGreater(est.score(X, y), 0.9)
        scores = cross_val_score(self.est(), X, y, groups=X["school"], cv=GroupKFold(3))
        self.assertTrue(np.all(np.isfinite(scores)), scores)
        self.assertGreater(scores.min(), 0.9, scores)  # zero-shot from the descriptors
        pipe = make_pipeline(clone(self.est())).fit(X, y)
        self.assertTrue(np.array_equal(pipe.predict(X), est.predict(X)))
        with self.assertRaisesRegex(ValueError, "feature names"):
            est.predict(X[list(reversed(X.columns))])
        with self.assertRaisesRegex(ValueError, "feature names"):
            est.predict(X.drop(columns="x3"))

    def test_grid_search(self):
        X, y = schools()
        grid = GridSearchCV(self.est(), {"k": [1, 3], "mu": [0.01, 1.0]}, cv=GroupKFold(3),
                            error_score="raise").fit(X, y, groups=X["school"])
        self.assertTrue(np.all(np.isfinite(grid.cv_results_["mean_test_score"])))
        self.assertEqual(grid.best_params_["k"], 3)
        self.assertEqual(grid.best_estimator_.L_.shape[1], 3)

    def test_randomized_search(self):
        X, y = schools()
        search = RandomizedSearchCV(self.est(), {"k": [1, 3], "mu": [0.01, 0.1, 1.0]}, n_iter=3,
                                    cv=GroupKFold(3), random_state=0, error_score="raise")
        search.fit(X, y, groups=X["school"])
        self.assertTrue(np.all(np.isfinite(search.cv_results_["mean_test_score"])))

    def test_labels_and_the_tie_at_margin_zero(self):
        # Labels 1 and 2, independent of x: the logistic optimum is theta = 0 exactly, every
        # margin is 0 and the prediction is the first class, as scikit-learn's.
        X, y = np.array([[1.0], [-1.0], [1.0], [-1.0]]), np.array([2, 2, 1, 1])
        est = sup.SingleTaskClassifier().fit(X, y)
        self.assertEqual(list(est.classes_), [1, 2])
        self.assertTrue(np.array_equal(est.decision_function(X), np.zeros(4)))
        self.assertEqual(list(est.predict(X)), [1, 1, 1, 1])
        self.assertTrue(np.array_equal(est.predict_proba(X), np.full((4, 2), 0.5)))
        self.assertTrue(np.allclose(est.predict_log_proba(X), np.log(0.5)))
        frame = pd.DataFrame({"task": ["a", "a", "b", "b"] * 2, "x": [1.0, -1.0] * 4})
        labels = np.array(["no", "yes", "yes", "no", "yes", "no", "no", "yes"])
        multi = sup.GoMtlClassifier(k=1, task_column="task").fit(frame, labels)
        self.assertEqual(list(multi.classes_), ["no", "yes"])
        self.assertEqual(set(multi.predict(frame)) <= {"no", "yes"}, True)

    def test_a_tool_that_cannot_work_raises(self):
        # ELLA has no zero-shot model: held-out tasks raise, never a NaN score.
        X, y = schools()
        ella = sup.EllaRegressor(k=2, task_column="school", descriptor_columns=["m1", "m2"])
        with self.assertRaisesRegex(ValueError, "never given"):
            cross_val_score(ella, X, y, groups=X["school"], cv=GroupKFold(3),
                            error_score="raise")


if __name__ == "__main__":
    unittest.main()
