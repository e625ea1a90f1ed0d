"""Fitted models persist: pickle, copy.deepcopy and joblib give twins.

For every estimator of tadell.supervised fitted on a small multi-task data
set (the layout and, for the online ones, partial_fit afterwards), and for
the core learners TaDeLL, PgElla, GoMtl and TaDeMtl: the restored copy
predicts bit for bit what the original predicts (every fitted array equal
bit for bit), and an online one continued with the same presentations
reaches the same bases as the original continued.
"""

import copy
import io
import pickle
import unittest

import joblib
import numpy as np
import pandas as pd

import tadell
from tadell import supervised as sup


def same(a, b):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return a.shape == b.shape and np.array_equal(a.view(np.uint64), b.view(np.uint64))


def data(classification, n_tasks=6, rows=25, seed=3):
    rng = np.random.default_rng(seed)
    frames, ys = [], []
    for t in range(n_tasks):
        m = rng.normal(size=2)
        X = rng.normal(size=(rows, 3))
        z = X @ (np.array([1.0, -0.5, 0.2]) * m[0] + np.array([0.3, 0.8, -1.0]) * m[1]) + 0.5
        y = np.where(z + 0.3 * rng.normal(size=rows) > 0, "mine", "clutter") \
            if classification else z + 0.1 * rng.normal(size=rows)
        frames.append(pd.DataFrame({"task": f"t{t}", "m1": m[0], "m2": m[1], "x1": X[:, 0],
                                    "x2": X[:, 1], "x3": X[:, 2]}))
        ys.append(y)
    return pd.concat(frames, ignore_index=True), np.concatenate(ys)


def round_trips(est):
    yield "pickle", pickle.loads(pickle.dumps(est))
    yield "deepcopy", copy.deepcopy(est)
    buffer = io.BytesIO()
    joblib.dump(est, buffer)
    buffer.seek(0)
    yield "joblib", joblib.load(buffer)


ESTIMATORS = ["SingleTaskRegressor", "SingleTaskClassifier", "EllaRegressor", "EllaClassifier",
              "TaDeLLRegressor", "TaDeLLClassifier", "GoMtlRegressor", "GoMtlClassifier",
              "TaDeMtlRegressor", "TaDeMtlClassifier"]


class Persistence(unittest.TestCase):
    def test_every_estimator(self):
        for name in ESTIMATORS:
            cls = getattr(sup, name)
            classification = name.endswith("Classifier")
            X, y = data(classification)
            new = np.asarray(X.task == "t5")
            if name.startswith("SingleTask"):
                X = X[["x1", "x2", "x3"]]
                est = cls().fit(X, y)
            else:
                est = cls(k=2, mu=0.01, task_column="task", descriptor_columns=["m1", "m2"])
                est.fit(X[~new], y[~new])
            more = X[new], y[new]  # t5: zero-shot (TaDeLL, TaDeMTL), then presented
            if not hasattr(est, "zero_shot"):
                X, y = X[~new], y[~new]
            out = {"predict": est.predict(X)}
            if classification:
                out["proba"] = est.predict_proba(X)
            for how, twin in round_trips(est):
                with self.subTest(name, how=how):
                    self.assertEqual(type(twin), type(est))
                    self.assertTrue(np.array_equal(twin.predict(X), out["predict"]))
                    if classification:
                        self.assertTrue(same(twin.predict_proba(X), out["proba"]))
                        self.assertTrue(np.array_equal(twin.classes_, est.classes_))
                    self.assertTrue(same(twin.coef_, est.coef_))
                    if hasattr(est, "partial_fit"):
                        a = copy.deepcopy(est).partial_fit(*more)
                        twin.partial_fit(*more)
                        self.assertTrue(same(a.L_, twin.L_))
                        self.assertTrue(same(a.coef_, twin.coef_))

    def test_core_learners(self):
        rng = np.random.default_rng(5)
        d, dm, T = 3, 2, 5
        alphas = rng.normal(size=(T, d))
        gammas = []
        for _ in range(T):
            A = rng.normal(size=(d, d))
            gammas.append(A @ A.T + 0.1 * np.eye(d))
        phis = rng.normal(size=(T, dm))
        for cls in (tadell.TaDeLL, tadell.PgElla):
            learner = cls(d, dm if cls is tadell.TaDeLL else 0, seed=7, k=2)
            for t in range(T - 1):
                learner.update(t, alphas[t], gammas[t], phis[t] if cls is tadell.TaDeLL else None)
            for how, twin in round_trips(learner):
                with self.subTest(cls.__name__, how=how):
                    self.assertTrue(same(twin.L, learner.L))
                    for t in range(T - 1):
                        self.assertTrue(same(twin.theta(t), learner.theta(t)))
                    phi = phis[T - 1] if cls is tadell.TaDeLL else None
                    a = copy.deepcopy(learner).update(T - 1, alphas[T - 1], gammas[T - 1], phi)
                    twin.update(T - 1, alphas[T - 1], gammas[T - 1], phi)
                    self.assertTrue(same(a.L, twin.L))
                    self.assertEqual(a.codes.keys(), twin.codes.keys())
        for cls in (tadell.GoMtl, tadell.TaDeMtl):
            learner = cls(d, dm if cls is tadell.TaDeMtl else 0, seed=7, k=2)
            learner.fit(alphas, gammas, phis if cls is tadell.TaDeMtl else None)
            for how, twin in round_trips(learner):
                with self.subTest(cls.__name__, how=how):
                    self.assertTrue(same(twin.L, learner.L))
                    self.assertEqual(twin.objective, learner.objective)
                    if cls is tadell.TaDeMtl:
                        self.assertTrue(same(twin.zero_shot(phis[0]), learner.zero_shot(phis[0])))


if __name__ == "__main__":
    unittest.main()
