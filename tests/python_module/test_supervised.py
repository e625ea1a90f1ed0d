"""tadell.supervised gives the supervised CLI's numbers bit for bit.

A one-trial landmine run (learning and zero-shot) is re-computed through the
module from its models/split_trial0.json (each task's training and
evaluation rows, the stream):

- load_csv with the config's data.csv section gives the run's data hash,
  and descriptor_features the saved phi of the training and test tasks;
- base_fit on each training task's training rows gives the saved alpha(t)
  and Gamma(t);
- the saved (alpha, Gamma, phi) fed to TaDeLL and PG-ELLA in stream order,
  with the CLI's learner seed, give the saved L, D, codes, policies and the
  test tasks' zero-shot codes and policies;
- the estimators (TaDeLLClassifier, EllaClassifier partial_fit over the
  same rows and standardised descriptors in stream order; TaDeMtlClassifier,
  GoMtlClassifier fit on them in the training tasks' order;
  SingleTaskClassifier for the single-task and pooled models) give
  supervised.csv's AUC and accuracy of every training task and zero-shot
  test task.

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


class SupervisedCliAgreement(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        out = os.path.join(cls.tmp.name, "run")
        subprocess.run([BINARY, "run", "configs/landmine.yaml", "trials=1",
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

    def with_constant(self, X):
        return np.hstack([X, np.ones((len(X), 1))])

    def seed(self, method):
        return sup.learner_seed(self.config["seed"], 0, method, len(self.split["train"]))

    def phis(self):
        raw = lambda names: np.array([self.by_name[n].descriptor for n in names])  # noqa: E731
        train, test = raw(self.split["train"]), raw(self.split["test"])
        options = self.config["descriptor"]
        return (sup.descriptor_features(train, train, **options),
                sup.descriptor_features(train, test, **options))

    def test_data_and_descriptors(self):
        self.assertEqual(self.data.source_hash, self.cli.summary["data"]["hash"])
        self.assertEqual(self.data.problem, "classification")
        self.assertEqual(len(self.data.tasks), self.cli.summary["data"]["tasks"])
        model = self.cli.models["tadell_trial0"]
        train_phi, test_phi = self.phis()
        for t in model["train"]:
            self.assertTrue(same(train_phi[t["task"]], t["phi"]), t["task_name"])
        for t in model["test"]:
            self.assertTrue(same(test_phi[t["task"]], t["phi"]), t["task_name"])

    def test_base_fit(self):
        for t in self.cli.models["tadell_trial0"]["train"]:
            X, y = self.part(t["task_name"], "train")
            fit = sup.base_fit(self.with_constant(X), y, "classification", **self.config["base"])
            self.assertTrue(same(fit.alpha, t["alpha"]), t["task_name"])
            self.assertTrue(same(fit.gamma, t["gamma"]), t["task_name"])

    def test_learners_on_the_saved_stream(self):
        for cls, method in [(tadell.TaDeLL, "tadell"), (tadell.PgElla, "ella")]:
            model = self.cli.models[f"{method}_trial0"]
            train = {t["task"]: t for t in model["train"]}
            dm = len(model["train"][0]["phi"]) if cls is tadell.TaDeLL else 0
            learner = cls(len(model["train"][0]["alpha"]), dm, seed=self.seed(method),
                          constant_features=1 if dm else 0, **self.config[method])
            for pos in self.split["stream"]:
                t = train[pos]
                learner.update(pos, t["alpha"], t["gamma"], t["phi"] if dm else None)
            self.assertTrue(same(learner.L, model["L"]), method)
            for pos, t in train.items():
                self.assertTrue(same(learner.codes[pos], t["s"]), (method, pos))
                self.assertTrue(same(learner.theta(pos), t["theta"]), (method, pos))
            if dm:
                self.assertTrue(same(learner.D, model["D"]))
                self.assertEqual(learner.zero_shot_mu, model["zero_shot_mu"])
                for t in model["test"]:
                    theta, code = learner.zero_shot(t["phi"], return_code=True)
                    self.assertTrue(same(theta, t["theta"]), t["task_name"])
                    self.assertTrue(same(code, t["s"]), t["task_name"])

    def cli_scores(self, experiment, method, split):
        t = self.cli.tables["supervised"]
        t = t[(t.experiment == experiment) & (t.method == method) & (t.split == split)]
        self.assertGreater(len(t), 0, (experiment, method, split))
        return {(str(r.task), r.metric): r.value for r in t.itertuples()}

    def check(self, scores, name, predictor, label):
        """supervised.csv's AUC and accuracy of task `name` under predictor's model."""
        X, y = self.part(name, "eval")
        self.assertTrue(same(predictor.score(X, y), scores[(name, "accuracy")]), (label, name))
        self.assertTrue(same(sup.auc(y, predictor.decision_function(X)), scores[(name, "auc")]),
                        (label, name))

    def online_estimator(self, cls, method):
        o = self.config[method]
        est = cls(k=o["k"], mu=o["mu"], lam=o["lambda"], C=self.config["base"]["c"],
                  random_state=self.seed(method))
        train_phi, _ = self.phis()
        for pos in self.split["stream"]:
            X, y = self.part(self.split["train"][pos], "train")
            est.partial_fit(X, y, task=pos, descriptor=train_phi[pos][:-1])
        return est

    def test_estimators_give_the_cli_scores(self):
        names = self.split["train"]
        ests = {}
        for cls, method in [(sup.TaDeLLClassifier, "tadell"), (sup.EllaClassifier, "ella")]:
            est = ests[method] = self.online_estimator(cls, method)
            self.assertEqual(est.tasks_, list(range(len(names))))
            self.assertTrue(same(est.L_, self.cli.models[f"{method}_trial0"]["L"]), method)
            scores = self.cli_scores("learning", method, "train")
            for pos, name in enumerate(names):
                self.check(scores, name, _Bound(est, pos), method)
        scores = self.cli_scores("zero_shot", "tadell", "test")
        _, test_phi = self.phis()
        for i, name in enumerate(self.split["test"]):
            model = ests["tadell"].zero_shot(test_phi[i][:-1])
            self.check(scores, name, model, "tadell zero-shot")

    def test_batch_estimators_give_the_cli_scores(self):
        names = self.split["train"]
        train_phi, test_phi = self.phis()
        parts = [self.part(name, "train") for name in names]
        ests = {}
        for cls, method in [(sup.TaDeMtlClassifier, "tademtl"), (sup.GoMtlClassifier, "go_mtl")]:
            o = self.config[method]
            est = ests[method] = cls(k=o["k"], mu=o["mu"], lam=o["lambda"], C=self.config["base"]["c"],
                      random_state=self.seed(method))
            descriptors = train_phi[:, :-1] if method == "tademtl" else None
            est.fit([p[0] for p in parts], [p[1] for p in parts], tasks=names,
                    descriptors=descriptors)
            self.assertTrue(same(est.L_, self.cli.models[f"{method}_trial0"]["L"]), method)
            scores = self.cli_scores("learning", method, "train")
            for name in names:
                self.check(scores, name, _Bound(est, name), method)
        scores = self.cli_scores("zero_shot", "tademtl", "test")
        for i, name in enumerate(self.split["test"]):
            self.check(scores, name, ests["tademtl"].zero_shot(test_phi[i][:-1]), "tademtl")

    def test_single_task_and_pooled(self):
        c = self.config["base"]["c"]
        scores = self.cli_scores("learning", "single_task", "train")
        for name in self.split["train"]:
            self.check(scores, name, sup.SingleTaskClassifier(C=c).fit(*self.part(name, "train")),
                       "single_task")
        parts = [self.part(name, "train") for name in self.split["train"]]
        pooled = sup.SingleTaskClassifier(C=c).fit(np.vstack([p[0] for p in parts]),
                                                   np.concatenate([p[1] for p in parts]))
        scores = self.cli_scores("zero_shot", "pooled", "test")
        for name in self.split["test"]:
            self.check(scores, name, pooled, "pooled")


class _Bound:
    """One task's model of a multi-task estimator, with the single-task interface."""

    def __init__(self, est, task):
        self.est, self.task = est, task

    def score(self, X, y):
        return self.est.score(X, y, task=self.task)

    def decision_function(self, X):
        return self.est.decision_function(X, task=self.task)


if __name__ == "__main__":
    unittest.main()
