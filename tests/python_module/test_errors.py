"""Bad inputs raise ValueError, KeyError or TypeError naming the argument,
and no input ends the interpreter (fuzz_module.py in a subprocess)."""

import os
import subprocess
import sys
import unittest

import numpy as np
import sklearn.exceptions

import tadell

HERE = os.path.dirname(os.path.abspath(__file__))


class Errors(unittest.TestCase):
    def setUp(self):
        self.learner = tadell.TaDeLL(2, 3, seed=1, k=2)
        self.learner.update(0, [0.5, -0.5], np.eye(2), [0.1, 0.2, 0.3])

    def raises(self, error, words, call, *args, **kwargs):
        with self.assertRaises(error) as ctx:
            call(*args, **kwargs)
        for w in words:
            self.assertIn(w, str(ctx.exception))

    def test_shapes(self):
        self.raises(ValueError, ["alpha", "dimension 0 must be 2"], self.learner.update, 1,
                    np.ones(3), np.eye(2), np.ones(3))
        self.raises(ValueError, ["gamma", "(3, 3)"], self.learner.update, 1, np.ones(2),
                    np.eye(3), np.ones(3))
        self.raises(ValueError, ["phi", "1 dimension", "(3, 3)"], self.learner.zero_shot, np.eye(3))
        self.raises(ValueError, ["gammas", "T = 2"], tadell.GoMtl(2, k=2).fit, np.ones((2, 2)),
                    np.ones((3, 2, 2)))

    def test_non_finite(self):
        self.raises(ValueError, ["gamma", "must be finite", "nan"], self.learner.update, 1,
                    np.ones(2), np.full((2, 2), np.nan), np.ones(3))
        self.raises(ValueError, ["phi", "inf"], self.learner.zero_shot, [0, np.inf, 0])
        self.raises(ValueError, ["'mu'", "finite"], tadell.TaDeLL, 2, 3, mu=float("nan"))

    def test_unknown_task_and_options(self):
        self.raises(KeyError, ["task 5", "never"], self.learner.theta, 5)
        self.raises(ValueError, ["'k'", ">= 1"], tadell.PgElla, 2, k=0)
        self.raises(ValueError, ["k = 9", "limit"], tadell.PgElla, 2, k=9)
        self.raises(ValueError, ["unknown key 'muu'", "did you mean 'mu'"], tadell.TaDeLL, 2, 3,
                    muu=1)
        self.raises(ValueError, ["'lasso.tolerance'"], tadell.TaDeLL, 2, 3,
                    lasso={"tolerance": -1})
        self.raises(ValueError, ["descriptor_dim"], tadell.TaDeLL, 2, 0)
        self.raises(ValueError, ["no zero-shot"], tadell.PgElla(2).zero_shot, [1.0])
        self.raises(ValueError, ["not fitted"], tadell.TaDeMtl(2, 1).zero_shot, [1.0])
        self.raises(ValueError, ["unknown domain 'smm'", "known"], tadell.Domain, "smm")
        self.raises(ValueError, ["'learner'", "allowed: enac, reinforce"], tadell.PolicyGradient,
                    "sm", tadell.Domain("sm").task([1, 0.1, 2]), learner="enacc")

    def test_domain_arguments(self):
        dom = tadell.Domain("sm")
        self.raises(ValueError, ["m = 0", "outside the range"], dom.task,
                    {"m": 0.0, "d": 0.1, "k": 2})
        self.raises(KeyError, ["needs parameter 'k'"], dom.task, {"m": 1.0, "d": 0.1})
        task = dom.task([1, 0.1, 2])
        self.raises(ValueError, ["episodes", "[1,"], dom.rollouts, task, [0, 0], 0, 1)
        self.raises(KeyError, ["unknown option 'horizn'"], dom.rollouts, task, [0, 0], 1, 1,
                    horizn=3)
        self.raises(TypeError, ["stream[1]"], dom.rollouts, task, [0, 0], 1, 1, (0, 1.5))
        self.raises(ValueError, ["seed", "2^64"], dom.simulate, task, [0, 0], seed=-1)

    def test_supervised(self):
        sup = tadell.supervised
        X, y = np.ones((4, 2)), np.array([0.0, 1.0, 0.0, 1.0])
        est = sup.TaDeLLClassifier(k=2).partial_fit(X, y, task=0, descriptor=[0.5])
        self.raises(ValueError, ["y holds labels outside classes_", "[0.0, 1.0]"],
                    est.partial_fit, X, [0, 1, 2, 1], task=1, descriptor=[1.0])
        self.raises(ValueError, ["X has 3 features", "expecting 2"], est.partial_fit,
                    np.ones((4, 3)), y, task=1, descriptor=[1.0])
        self.raises(ValueError, ["X", "NaN"], est.predict, [[np.nan, 0.0]], task=0)
        self.raises(ValueError, ["descriptor has 2 features", "expecting 1"], est.zero_shot,
                    [1.0, 2.0])
        self.raises(ValueError, ["descriptors", "needs one per task"], est.partial_fit, X, y,
                    task=1)
        self.raises(ValueError, ["task 7", "never given"], est.predict_proba, X, task=7)
        self.raises(ValueError, ["cannot be mixed"], est.partial_fit, X, y, task="a",
                    descriptor=[1.0])
        self.raises(ValueError, ["y has 3 entries", "4 rows"], est.score, X, y[:3], task=0)
        for label, words in [(None, ["tasks", "None"]), (float("nan"), ["tasks", "NaN"]),
                             (True, ["tasks", "bool"]), ([1], ["tasks", "hashable"])]:
            self.raises(ValueError, words, sup.GoMtlClassifier().fit, [X, X], [y, y],
                        tasks=[label, "b"])
        for label, words in [(float("inf"), ["task", "inf"]), (np.bool_(False), ["bool"])]:
            self.raises(ValueError, words, est.partial_fit, X, y, task=label, descriptor=[1.0])
        self.assertEqual(est.tasks_, [0], "a failed partial_fit adds no task")
        est.set_params(k=3)
        self.raises(ValueError, ["set_params after partial_fit", "call fit"], est.partial_fit,
                    X, y, task=1, descriptor=[1.0])
        self.raises(ValueError, ["mu must be >= 0"], sup.EllaRegressor(mu=-1).partial_fit, X,
                    y, 0)
        self.raises(ValueError, ["C must be > 0"], sup.EllaClassifier(C=0).partial_fit, X, y, 0)
        self.raises(ValueError, ["random_state"], sup.GoMtlRegressor(random_state=-1).fit, [X],
                    [y])
        for k, words in [("2", ["k must be a whole number", "'2'"]),
                         (None, ["k must be a whole number", "None"]), (2.5, ["k", "2.5"]),
                         (True, ["k", "True"])]:
            self.raises(ValueError, words, sup.GoMtlRegressor(k=k).fit, [X], [y])
        self.assertEqual(sup.GoMtlRegressor(k=np.float64(2.0)).fit([X], [y]).L_.shape[1], 2)
        self.raises(ValueError, ["Invalid parameter 'muu'"], sup.TaDeLLRegressor().set_params,
                    muu=1)
        self.raises(sup.NotFittedError, ["not fitted"], sup.EllaRegressor().predict, X, task=0)
        self.assertTrue(issubclass(sup.NotFittedError, sklearn.exceptions.NotFittedError))
        self.raises(ValueError, ["descriptors must have 2 rows"], sup.TaDeMtlRegressor().fit,
                    [X, X], [y, y], descriptors=[[1.0]])
        self.raises(ValueError, ["tasks must be distinct labels"], sup.GoMtlRegressor().fit,
                    [X, X], [y, y], tasks=["a", "a"])
        self.raises(ValueError, ["Complex data not supported"], sup.SingleTaskRegressor().fit,
                    X + 1j, y)
        self.raises(ValueError, ["0 feature(s)"], sup.SingleTaskRegressor().fit,
                    np.ones((4, 0)), y)
        self.raises(ValueError, ["exactly 2 classes", "3 class"],
                    sup.SingleTaskClassifier().fit, np.eye(4)[:, :2], [0, 1, 2, 1])
        self.raises(ValueError, ["problem must be", "'regresion'"], sup.base_fit, X, y,
                    "regresion")
        self.raises(ValueError, ["data.csv: unknown key 'fil'", "did you mean 'file'"],
                    sup.load_csv, fil="x.csv")
        self.raises(ValueError, ["'nope.csv' does not exist"], sup.load_csv, file="nope.csv",
                    task="t", features=["a"], target="y", descriptor=["rows"])

    def test_gamma_must_be_symmetric_psd(self):
        learner = tadell.TaDeLL(2, 1, k=1)
        self.raises(ValueError, ["gamma of task 3", "positive semi-definite"], learner.update,
                    3, [0.0, 0.0], [[1.0, 0.0], [0.0, -1.0]], [1.0])
        self.raises(ValueError, ["gamma of task 4", "symmetric"], learner.update, 4,
                    [0.0, 0.0], [[1.0, 0.5], [0.0, 1.0]], [1.0])
        self.raises(ValueError, ["gamma of task 0", "positive semi-definite"],
                    tadell.GoMtl(2, k=1).fit, [[0.0, 0.0]], [[[1.0, 2.0], [2.0, 1.0]]])
        learner.update(0, [0.0, 0.0], [[1.0, 1.0], [1.0, 1.0]], [1.0])  # PSD, singular: taken
        self.assertEqual(learner.tasks, [0])

    def test_fuzz_never_crashes(self):
        proc = subprocess.run([sys.executable, os.path.join(HERE, "fuzz_module.py"), "400", "23"],
                              capture_output=True, text=True, timeout=120)
        self.assertEqual(proc.returncode, 0, proc.stdout + proc.stderr)
        self.assertIn("400 calls", proc.stdout)


if __name__ == "__main__":
    unittest.main()
