#!/usr/bin/env python3
"""ELLA as the public implementation computes it, on a tadell run's splits.

An independent re-implementation (NumPy and scikit-learn, written from the
algorithm of the public ELLA code of Ruvolo & Eaton 2013 and its landmine
example, not from tadell) of that code's ELLA, run on the training and
evaluation rows of every trial of a tadell run of configs/landmine_ella.yaml
(models/split_trial<r>.json), in the run's stream order; then its AUC on
each field's evaluation rows beside tadell's ELLA from supervised.csv.
What the public code does, per task t in order:
  * theta_t: scikit-learn's LogisticRegression(C, fit_intercept=False) on the
    task's training rows (features with a constant 1 appended);
  * D_t = X' diag(p (1 - p)) X / (2 n) + I / (2 C)   (its Hessian);
  * s_t = scikit-learn's Lasso(alpha = mu / (2 n), fit_intercept=False) of
    D_t^(1/2) theta_t on D_t^(1/2) L;
  * A += (s s') kron D_t, b += vec(D_t theta_t s'), then
    vec(L) = (A / T + lam I)^-1 b / T, T the tasks seen; a column of L whose
    entries sum to ~0 is redrawn.
The model of task t is L s_t with the L and s_t of the end of the stream.
Its mu and lam are the public example's (1 and 1e-5); tadell's config maps
them to its own scaling (configs/landmine_ella.yaml). The two differ in
that mapping (one mu for tasks of different sizes), in Gamma's penalty part
and in L's random start, so the AUCs agree closely, not exactly; this
script reports the difference and fails beyond --tol.

usage: ella_reference.py RUN_DIR [--data-root DIR] [--mu 1] [--lam 1e-5] [--tol 0.01]
"""
import argparse
import csv
import glob
import json
import os
import sys

try:
    import numpy as np
    import yaml
    from scipy.linalg import sqrtm
    from sklearn.linear_model import Lasso, LogisticRegression
    from sklearn.metrics import roc_auc_score
except ImportError as e:  # pragma: no cover
    sys.exit("ella_reference: needs numpy, scipy, PyYAML and scikit-learn (Debian: python3-numpy "
             "python3-scipy python3-yaml python3-sklearn; run with /usr/bin/python3): %s" % e)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from supervised_check.data import Data  # noqa: E402  (the raw data as the config names them)


class PublicElla:
    def __init__(self, d, k, mu, lam, c, rng):
        self.d, self.k, self.mu, self.lam, self.c = d, k, mu, lam, c
        self.rng = rng
        self.basis = rng.standard_normal((d, k))
        self.a = np.zeros((d * k, d * k))
        self.b = np.zeros(d * k)
        self.codes = {}

    def observe(self, task, x, y):
        n = x.shape[0]
        model = LogisticRegression(C=self.c, fit_intercept=False, max_iter=10000).fit(x, y)
        theta = model.coef_[0]
        p = 1.0 / (1.0 + np.exp(-(x @ theta)))
        dt = (x.T * (p * (1 - p))) @ x / (2.0 * n) + np.eye(self.d) / (2.0 * self.c)
        root = np.real(sqrtm(dt))
        s = Lasso(alpha=self.mu / (2.0 * n), fit_intercept=False).fit(root @ self.basis,
                                                                      root @ theta).coef_
        self.codes[task] = s
        self.a += np.kron(np.outer(s, s), dt)
        self.b += (dt @ np.outer(theta, s)).reshape(-1, order="F")
        t = len(self.codes)
        vec = np.linalg.solve(self.a / t + self.lam * np.eye(self.d * self.k), self.b / t)
        self.basis = vec.reshape(self.d, self.k, order="F")
        for j in range(self.k):
            if abs(self.basis[:, j].sum()) < 1e-8:
                self.basis[:, j] = self.rng.standard_normal(self.d)

    def theta(self, task):
        return self.basis @ self.codes[task]


def tadell_auc(run, trial):
    per_task = {}
    with open(os.path.join(run, "supervised.csv")) as f:
        for r in csv.DictReader(f):
            if (r["experiment"] == "learning" and r["method"] == "ella" and r["metric"] == "auc"
                    and int(r["trial"]) == trial):
                per_task[r["task"]] = float(r["value"])
    return per_task


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run_dir")
    ap.add_argument("--data-root", default=".")
    ap.add_argument("--mu", type=float, default=1.0)
    ap.add_argument("--lam", type=float, default=1e-5)
    ap.add_argument("--tol", type=float, default=0.01,
                    help="largest allowed |mean AUC difference| over trials")
    args = ap.parse_args()
    cfg = yaml.safe_load(open(os.path.join(args.run_dir, "config.yaml")))
    data = Data(cfg, args.data_root)  # the raw features, the constant one appended (as the public code)
    x = {t: np.hstack([v, np.ones((v.shape[0], 1))]) for t, v in data.x.items()}
    y = data.y
    k, c = cfg["ella"]["k"], cfg["base"]["c"]
    diffs = []
    print("trial  public-ELLA AUC  tadell ELLA AUC  difference")
    for path in sorted(glob.glob(os.path.join(args.run_dir, "models", "split_trial*.json"))):
        split = json.load(open(path))
        trial = split["trial"]
        model = PublicElla(x[split["train"][0]].shape[1], k, args.mu, args.lam, c,
                           np.random.default_rng(trial))
        for pos in split["stream"]:
            name = split["train"][pos]
            rows = split["rows"][name]["train"]
            model.observe(name, x[name][rows], y[name][rows])
        ref = {}
        for name in split["train"]:
            rows = split["rows"][name]["eval"]
            ref[name] = roc_auc_score(y[name][rows], x[name][rows] @ model.theta(name))
        ours = tadell_auc(args.run_dir, trial)
        if set(ours) != set(ref):
            raise ValueError("trial %d: supervised.csv's ELLA tasks differ from the split's" % trial)
        a, b = np.mean(list(ref.values())), np.mean([ours[t] for t in ref])
        diffs.append(b - a)
        print("%5d  %15.4f  %15.4f  %+10.4f" % (trial, a, b, b - a))
    if not diffs:
        raise ValueError("no models/split_trial*.json under %s" % args.run_dir)
    mean = float(np.mean(diffs))
    print("mean difference (tadell - public ELLA) over %d trials: %+.4f (tolerance %.4f)"
          % (len(diffs), mean, args.tol))
    return 0 if abs(mean) <= args.tol else 1


if __name__ == "__main__":
    try:
        sys.exit(main())
    except (OSError, ValueError, KeyError) as e:
        sys.exit("ella_reference: %s" % e)
