"""The Python module gives the CLI's numbers bit for bit.

A tiny CLI run (sm, 4 training tasks, 1 trial; a seed whose lifelong
schedule presents each task once, so the saved model's latest (alpha, Gamma,
phi) of every task is the whole stream) is re-computed through the module:

- the tasks from the CLI's task streams equal tasks.csv, and the descriptor
  map gives the saved phi;
- the (alpha, Gamma, phi) stream fed to TaDeLL and PG-ELLA, in the order of
  sessions.csv, gives the saved bases L and D, codes s, policies theta and
  the zero-shot codes and policies of the test tasks; the batch learners
  (GO-MTL, TaDeMTL) fitted to the saved tasks give their saved models;
- rollouts from the CLI's streams give curves.csv's, zero_shot.csv's and
  sessions.csv's rewards, and `tadell simulate` its trajectory's.

Run with TADELL_BINARY (the tadell executable) and the module importable.
"""

import csv
import io
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

import tadell

BINARY = os.environ.get("TADELL_BINARY", "tadell")
SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TRAIN = 4


def permutation_seed(n):
    """The first seed whose trial-0 schedule presents each of n tasks once."""
    for seed in range(1, 1000):
        if sorted(tadell.lifelong_schedule(seed, 0, n)) == list(range(n)) and \
                len(tadell.lifelong_schedule(seed, 0, n)) == n:
            return seed
    raise AssertionError("no seed in 1..999 gives a schedule without revisits")


def same(a, b):
    """Equal bit for bit (same shape, every double identical)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return a.shape == b.shape and np.array_equal(a.view(np.uint64), b.view(np.uint64))


class CliAgreement(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.seed = permutation_seed(TRAIN)
        out = os.path.join(cls.tmp.name, "run")
        subprocess.run([BINARY, "run", os.path.join(SOURCE, "configs", "smoke.yaml"),
                        f"seed={cls.seed}", "trials=1", f"tasks.train={TRAIN}",
                        "methods=[pg,pg_ella,tadell,go_mtl,tademtl]",
                        "experiments=[learning,zero_shot]", "--out", out, "--threads", "2"],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        cls.cli = tadell.results.load(out)
        cls.config = cls.cli.config
        cls.domain = tadell.Domain(cls.config["domain"]["name"])

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def task_rows(self, split):
        t = self.cli.tables["tasks"]
        return t[t.split == split].sort_values("task")

    def tasks(self, split):
        spec = self.domain.spec
        out = []
        for _, row in self.task_rows(split).iterrows():
            params = [row[p["name"]] for p in spec["params"]]
            x0 = [row["x0_" + s] for s in spec["state_names"]]
            out.append(self.domain.task(params, x0))
        return out

    def stream_order(self):
        sessions = self.cli.tables["sessions"].sort_values("presentation")
        self.assertEqual(sorted(sessions.task), list(range(TRAIN)), "each task presented once")
        return list(sessions.task)

    def test_tasks_and_descriptors(self):
        split_index = {"train": 0, "tune": 1, "test": 2}
        for split, index in split_index.items():
            for i, task in enumerate(self.tasks(split)):
                drawn = self.domain.sample_task(self.seed, (0, "task", index, i))
                self.assertTrue(same(drawn.params, task.params), (split, i))
                self.assertTrue(same(drawn.x0, task.x0), (split, i))
        phi = tadell.descriptor_map(self.domain, self.tasks("train"), **self.config["descriptor"])
        model = self.cli.models["tadell_trial0"]
        for t in model["train"]:
            self.assertTrue(same(phi.phi(self.tasks("train")[t["task"]]), t["phi"]))
        for t in model["test"]:
            self.assertTrue(same(phi.phi(self.tasks("test")[t["task"]]), t["phi"]))

    def online(self, cls, method):
        model = self.cli.models[f"{method}_trial0"]
        train = {t["task"]: t for t in model["train"]}
        dm = len(model["train"][0]["phi"])
        learner = cls(self.domain.spec["policy_dim"], dm if cls is tadell.TaDeLL else 0,
                      seed=tadell.learner_seed(self.seed, 0, method), **self.config[method])
        for task in self.stream_order():
            t = train[task]
            learner.update(task, t["alpha"], t["gamma"], t["phi"])
        self.assertTrue(same(learner.L, model["L"]), method + ": L")
        for task, t in train.items():
            self.assertTrue(same(learner.codes[task], t["s"]), f"{method}: s({task})")
            self.assertTrue(same(learner.theta(task), t["theta"]), f"{method}: theta({task})")
        return learner, model

    def test_tadell_stream(self):
        learner, model = self.online(tadell.TaDeLL, "tadell")
        self.assertTrue(same(learner.D, model["D"]))
        self.assertEqual(learner.zero_shot_mu, model["zero_shot_mu"])
        for t in model["train"]:
            self.assertEqual(learner.rhos[t["task"]], t["rho"])
        for t in model["test"]:
            theta, code = learner.zero_shot(t["phi"], return_code=True)
            self.assertTrue(same(code, t["s"]), f"zero-shot s({t['task']})")
            self.assertTrue(same(theta, t["theta"]), f"zero-shot theta({t['task']})")

    def test_pg_ella_stream(self):
        self.online(tadell.PgElla, "pg_ella")

    def test_batch_learners(self):
        for cls, method in ((tadell.GoMtl, "go_mtl"), (tadell.TaDeMtl, "tademtl")):
            model = self.cli.models[f"{method}_trial0"]
            train = sorted(model["train"], key=lambda t: t["task"])
            uses_phi = cls is tadell.TaDeMtl
            learner = cls(self.domain.spec["policy_dim"], len(train[0]["phi"]) if uses_phi else 0,
                          seed=tadell.learner_seed(self.seed, 0, method), **self.config[method])
            learner.fit([t["alpha"] for t in train], [t["gamma"] for t in train],
                        [t["phi"] for t in train] if uses_phi else None)
            self.assertTrue(same(learner.L, model["L"]), method)
            self.assertTrue(same(learner.objective, model["objective"]), method)
            for t in train:
                self.assertTrue(same(learner.theta(t["task"]), t["theta"]), method)
            for t in model.get("test", []):
                self.assertTrue(same(learner.zero_shot(t["phi"]), t["theta"]), method)

    def pg(self, task):
        d = self.config["domain"]
        return tadell.PolicyGradient(self.domain, task, horizon=d["horizon"],
                                     start_noise=d["start_noise"], action_cost=d["action_cost"],
                                     fail_reward=d["fail_reward"], **self.config["pg"])

    def test_rollout_rewards(self):
        curves = self.cli.tables["curves"]
        episodes = self.config["evaluation"]["episodes"]
        d, pg_options = self.config["domain"], self.config["pg"]
        model = {t["task"]: t for t in self.cli.models["tadell_trial0"]["train"]}
        for i, task in enumerate(self.tasks("train")):
            row = curves[(curves.phase == "learning") & (curves.method == "tadell") &
                         (curves.task == i) & (curves.iteration == 0)]
            stream = (0, "learning-eval", i, 0)
            reward = self.pg(task).evaluate(model[i]["theta"], episodes, self.seed, stream)
            self.assertTrue(same(reward, row.reward.iloc[0]), f"learning curve of task {i}")
            batch = self.domain.rollouts(task, model[i]["theta"], episodes, self.seed, stream,
                                         horizon=d["horizon"], sigma=pg_options["sigma"],
                                         gamma=pg_options["gamma"], start_noise=d["start_noise"],
                                         action_cost=d["action_cost"],
                                         fail_reward=d["fail_reward"], score=False)
            self.assertTrue(same(batch["mean_average_reward"], row.reward.iloc[0]))
        zero_shot = self.cli.tables["zero_shot"]
        for t in self.cli.models["tadell_trial0"]["test"]:
            row = zero_shot[(zero_shot.method == "tadell") & (zero_shot.task == t["task"])]
            reward = self.pg(self.tasks("test")[t["task"]]).evaluate(
                t["theta"], episodes, self.seed, (0, "warm_start-eval", t["task"], 0))
            self.assertTrue(same(reward, row.reward.iloc[0]), f"zero-shot of test task {t['task']}")

    def test_session_rewards(self):
        """A first session's first PG batch: theta_init on the session stream."""
        sessions = self.cli.tables["sessions"]
        tasks = self.tasks("train")
        for row in sessions.itertuples():
            pg = self.pg(tasks[row.task])
            _, reward = pg.iterate(np.zeros(self.domain.spec["policy_dim"]), self.seed,
                                   (0, "session", row.presentation, 0))
            self.assertTrue(same(reward, row.reward_first), f"session {row.presentation}")

    def test_simulate(self):
        out = subprocess.run([BINARY, "simulate", "--domain", "sm", "--task", "m=1.5,d=0.1,k=3",
                              "--x0", "0.5,-0.2", "--theta", "-1,-0.5", "--sigma", "0.3",
                              "--steps", "40", "--seed", "11"],
                             check=True, capture_output=True, text=True).stdout
        rows = list(csv.DictReader(io.StringIO(out)))
        task = self.domain.task({"m": 1.5, "d": 0.1, "k": 3}, x0=[0.5, -0.2])
        traj = self.domain.simulate(task, [-1, -0.5], sigma=0.3, steps=40, seed=11)
        self.assertTrue(same(traj["rewards"], [float(r["reward"]) for r in rows]))
        self.assertTrue(same(traj["states"][:, 0], [float(r["p"]) for r in rows]))


if __name__ == "__main__":
    unittest.main()
