"""tadell.supervised gives the supervised CLI's numbers bit for bit.

A one-trial run (learning and zero-shot) of configs/landmine.yaml
(classification) and of configs/school.yaml (regression: the target
centring and the coupling scale matter) is re-computed through the module
from its models/split_trial0.json (each task's training and evaluation
rows, the stream):

- load_csv with the config's data.csv section gives the run's data hash,
  and descriptor_features the saved phi of the training and test tasks;
- fit_preprocess on the training tasks' training rows gives the saved
  preprocessing statistics, and base_fit on each training part so
  transformed the saved alpha(t), Gamma(t);
- the saved (alpha / c, Gamma, phi) fed to TaDeLL and PG-ELLA in stream
  order, with the CLI's learner seed, give the saved L, D, codes, c L s and
  the test tasks' zero-shot codes and policies;
- the estimators on the raw rows and raw descriptors (online: fit with the
  CLI's stream; batch: fit in the training tasks' order) give the saved L
  and supervised.csv's scores of every training task and zero-shot test
  task; the single-task, pooled and constant models give theirs.

Run from the repository's root (the config's data paths are relative) with
TADELL_BINARY (the tadell executable) and the module importable.
"""

import os
import subprocess
import tempfile
import unittest

import numpy as np

import tadell
from tadell import supervised as sup

BINARY = os.environ.get("TADELL_BINARY", "tadell")
SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def same(a, b):
    """Equal bit for bit (same shape, every double identical)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return a.shape == b.shape and np.array_equal(a.view(np.uint64), b.view(np.uint64))


def with_constant(X):
    return np.hstack([X, np.ones((len(X), 1))])


class _Agreement:
    CONFIG = None
    METHODS = "[single_task,ella,tadell,go_mtl,tademtl,pooled,constant]"

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        out = os.path.join(cls.tmp.name, "run")
        subprocess.run([BINARY, "run", cls.CONFIG, "trials=1", f"methods={cls.METHODS}",
                        "experiments=[learning,zero_shot]", "--out", out], cwd=SOURCE, check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        cls.cli = tadell.results.load(out)
        cls.config = cls.cli.config
        cwd = os.getcwd()
        os.chdir(SOURCE)
        try:
            cls.data = sup.load_csv(**cls.config["data"]["csv"])
        finally:
            os.chdir(cwd)
        cls.problem = cls.data.problem
        cls.split = cls.cli.models["split_trial0"]
        cls.by_name = {t.name: t for t in cls.data.tasks}

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def part(self, name, which):
        """(X, y) of task `name`'s training or evaluation rows, in the saved order."""
        t = self.by_name[name]
        rows = self.split["rows"][name][which]
        return t.X[rows], t.y[rows]

    def raw_descriptors(self, names):
        return np.array([self.by_name[n].descriptor for n in names])

    def seed(self, method):
        return sup.learner_seed(self.config["seed"], 0, method, len(self.split["train"]))

    def base_options(self):
        return dict(self.config["base"])

    def preprocess(self):
        parts = [self.part(n, "train") for n in self.split["train"]]
        return sup.fit_preprocess([with_constant(X) for X, _ in parts], [y for _, y in parts],
                                  self.problem, **self.config["preprocess"])

    def test_data_descriptors_and_preprocessing(self):
        self.assertEqual(self.data.source_hash, self.cli.summary["data"]["hash"])
        model = self.cli.models["tadell_trial0"]
        train = self.raw_descriptors(self.split["train"])
        options = self.config["descriptor"]
        train_phi = sup.descriptor_features(train, train, **options)
        test_phi = sup.descriptor_features(train, self.raw_descriptors(self.split["test"]),
                                           **options)
        for t in model["train"]:
            self.assertTrue(same(train_phi[t["task"]], t["phi"]), t["task_name"])
        for t in model["test"]:
            self.assertTrue(same(test_phi[t["task"]], t["phi"]), t["task_name"])
        pre = self.preprocess()
        for key, value in model["preprocess"].items():
            self.assertTrue(same(pre[key], value), key)

    def test_base_fit(self):
        pre = self.preprocess()
        for t in self.cli.models["tadell_trial0"]["train"]:
            X, y = self.part(t["task_name"], "train")
            Xt, yt = sup.apply_preprocess(pre, with_constant(X), y)
            fit = sup.base_fit(Xt, yt, self.problem, **self.base_options())
            self.assertTrue(same(fit.alpha, t["alpha"]), t["task_name"])
            self.assertTrue(same(fit.gamma, t["gamma"]), t["task_name"])

    def test_learners_on_the_saved_stream(self):
        c = self.cli.models["tadell_trial0"]["preprocess"]["coupling_scale"]
        for cls, method in [(tadell.TaDeLL, "tadell"), (tadell.PgElla, "ella")]:
            model = self.cli.models[f"{method}_trial0"]
            train = {t["task"]: t for t in model["train"]}
            dm = len(model["train"][0]["phi"]) if cls is tadell.TaDeLL else 0
            learner = cls(len(model["train"][0]["alpha"]), dm, seed=self.seed(method),
                          constant_features=1 if dm else 0, **self.config[method])
            for pos in self.split["stream"]:
                t = train[pos]
                learner.update(pos, np.array(t["alpha"]) / c, t["gamma"],
                               t["phi"] if dm else None)
            self.assertTrue(same(learner.L, model["L"]), method)
            for pos, t in train.items():
                self.assertTrue(same(learner.codes[pos], t["s"]), (method, pos))
                self.assertTrue(same(c * learner.theta(pos), t["theta"]), (method, pos))
            if dm:
                self.assertTrue(same(learner.D, model["D"]))
                for t in model["test"]:
                    theta, code = learner.zero_shot(t["phi"], return_code=True)
                    self.assertTrue(same(c * theta, t["theta"]), t["task_name"])
                    self.assertTrue(same(code, t["s"]), t["task_name"])

    def cli_scores(self, experiment, method, split):
        t = self.cli.tables["supervised"]
        t = t[(t.experiment == experiment) & (t.method == method) & (t.split == split)]
        self.assertGreater(len(t), 0, (experiment, method, split))
        return {(str(r.task), r.metric): r.value for r in t.itertuples()}

    def check(self, scores, name, theta=None, est=None, task=None, label=""):
        """supervised.csv's scores of task `name`: of the raw model theta (sup.evaluate), or
        of an estimator's (score and decision_function / predict, with `task`)."""
        X, y = self.part(name, "eval")
        kw = {} if task is None else {"task": task}
        if theta is not None:
            got = sup.evaluate(with_constant(X), y, theta, self.problem)
        elif self.problem == "classification":
            got = {"accuracy": est.score(X, y, **kw),
                   "auc": sup.auc(y, est.decision_function(X, **kw))}
        else:
            got = {"rmse": sup.rmse(y, est.predict(X, **kw))}
            if task is not None:
                got["explained_variance"] = est.score(X, y, **kw)
        for metric, value in got.items():
            self.assertTrue(same(value, scores[(name, metric)]), (label, name, metric))

    def estimator(self, cls, method):
        o = self.config[method]
        base = self.base_options()
        extra = {"C": base["c"]} if self.problem == "classification" else {"beta": base["beta"]}
        return cls(k=o["k"], mu=o["mu"], lam=o["lambda"], random_state=self.seed(method),
                   **extra)

    def test_online_estimators(self):
        names = self.split["train"]
        parts = [self.part(n, "train") for n in names]
        kinds = {"classification": (sup.TaDeLLClassifier, sup.EllaClassifier),
                 "regression": (sup.TaDeLLRegressor, sup.EllaRegressor)}[self.problem]
        ests = {}
        for cls, method in zip(kinds, ["tadell", "ella"]):
            est = ests[method] = self.estimator(cls, method)
            est.fit([p[0] for p in parts], [p[1] for p in parts], tasks=range(len(names)),
                    descriptors=self.raw_descriptors(names), stream=self.split["stream"])
            self.assertEqual(est.tasks_, list(range(len(names))))
            self.assertTrue(same(est.L_, self.cli.models[f"{method}_trial0"]["L"]), method)
            scores = self.cli_scores("learning", method, "train")
            for pos, name in enumerate(names):
                self.check(scores, name, est=est, task=pos, label=method)
        scores = self.cli_scores("zero_shot", "tadell", "test")
        test = self.raw_descriptors(self.split["test"])
        for i, name in enumerate(self.split["test"]):
            self.check(scores, name, est=ests["tadell"].zero_shot(test[i]), label="zero-shot")

    def test_batch_estimators(self):
        names = self.split["train"]
        parts = [self.part(n, "train") for n in names]
        kinds = {"classification": (sup.TaDeMtlClassifier, sup.GoMtlClassifier),
                 "regression": (sup.TaDeMtlRegressor, sup.GoMtlRegressor)}[self.problem]
        ests = {}
        for cls, method in zip(kinds, ["tademtl", "go_mtl"]):
            est = ests[method] = self.estimator(cls, method)
            est.fit([p[0] for p in parts], [p[1] for p in parts], tasks=names,
                    descriptors=self.raw_descriptors(names))
            self.assertTrue(same(est.L_, self.cli.models[f"{method}_trial0"]["L"]), method)
            scores = self.cli_scores("learning", method, "train")
            for name in names:
                self.check(scores, name, est=est, task=name, label=method)
        scores = self.cli_scores("zero_shot", "tademtl", "test")
        test = self.raw_descriptors(self.split["test"])
        for i, name in enumerate(self.split["test"]):
            self.check(scores, name, est=ests["tademtl"].zero_shot(test[i]), label="tademtl")
        # The single-task models: alpha~(t) of the estimator, mapped to the raw data.
        scores = self.cli_scores("learning", "single_task", "train")
        for i, name in enumerate(names):
            theta = sup.raw_model(ests["go_mtl"].preprocess_, ests["go_mtl"].alphas_[i])
            self.check(scores, name, theta=theta, label="single_task")

    def test_pooled_and_constant(self):
        names = self.split["train"]
        parts = [self.part(n, "train") for n in names]
        base = self.base_options()
        pooled = (sup.SingleTaskClassifier(C=base["c"]) if self.problem == "classification"
                  else sup.SingleTaskRegressor(beta=base["beta"]))
        pooled.fit(np.vstack([p[0] for p in parts]), np.concatenate([p[1] for p in parts]))
        pre = self.preprocess()
        transformed = [sup.apply_preprocess(pre, with_constant(X), y) for X, y in parts]
        constant = sup.raw_model(pre, sup.constant_model([t[0] for t in transformed],
                                                         [t[1] for t in transformed],
                                                         self.problem))
        pooled_scores = self.cli_scores("zero_shot", "pooled", "test")
        constant_scores = self.cli_scores("zero_shot", "constant", "test")
        for name in self.split["test"]:
            self.check(pooled_scores, name, est=pooled, label="pooled")
            self.check(constant_scores, name, theta=constant, label="constant")


class Landmine(_Agreement, unittest.TestCase):
    CONFIG = "configs/landmine.yaml"


class School(_Agreement, unittest.TestCase):
    CONFIG = "configs/school.yaml"


if __name__ == "__main__":
    unittest.main()
