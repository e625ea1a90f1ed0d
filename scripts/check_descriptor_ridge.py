#!/usr/bin/env python3
"""Independent NumPy re-computation of descriptor_ridge's saved models.

For every models/descriptor_ridge_trial<r>.json of RESULTS_DIR it refits,
from the saved training tasks' alpha(t), Gamma(t) and features phi(t) (the
descriptor without its constant feature), the ridge regression of
docs/method.md, section 4.9:

  W = argmin (1/T) sum_t ||alpha(t) - W [phi(t); 1]||^2_{A_t} + ridge ||W_phi||_F^2

(A_t = Gamma(t) with gamma_weighted, else I; the intercept column is not
penalised), by NumPy's least squares on the stacked, whitened system (not
the normal equations the C++ solves), and checks the saved W and every test
task's zero-shot theta = c W [phi; 1] (phi without its constant feature) to
--tol (default 1e-10) in max |difference| / (1 + max |W|).

c is the coupling scale of a supervised run (docs/supervised_method.md,
Eq. P3; the model file's preprocess.coupling_scale): the learner observes
alpha~(t) / c, so the saved alpha(t) and W are at that scale and the saved
zero-shot theta is c W [phi; 1], a model of the transformed data. An RL
run's file has no preprocess block: c = 1.

usage: check_descriptor_ridge.py RESULTS_DIR [--tol 1e-10]
"""
import argparse
import glob
import json
import os
import sys

try:
    import numpy as np
except ImportError:  # the first python3 on PATH may lack numpy: rerun with the system's
    if os.path.exists("/usr/bin/python3") and sys.executable != "/usr/bin/python3":
        os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
    sys.exit("check_descriptor_ridge: needs numpy")


def fit(model):
    """W by least squares: rows sqrt(A_t/T) (W x_t - alpha_t) and sqrt(ridge) W_phi."""
    train = model["train"]
    t_count = len(train)
    x = [np.append(np.array(t["features"], float), 1.0) for t in train]
    d, p1 = len(train[0]["alpha"]), len(x[0])
    blocks, rhs = [], []
    for t, xt in zip(train, x):
        a = np.array(t["gamma"], float) if model["gamma_weighted"] else np.eye(d)
        # A = R'R (A is symmetric positive definite: its Cholesky factor)
        r = np.linalg.cholesky(a / t_count).T
        # vec(W x) = (x' kron I) vec(W), vec stacking W's columns
        blocks.append(r @ np.kron(xt[None, :], np.eye(d)))
        rhs.append(r @ np.array(t["alpha"], float))
    ridge = model["ridge"]
    for j in range(p1 - 1):  # the intercept column (the last) unpenalised
        e = np.zeros((d, d * p1))
        e[:, j * d:(j + 1) * d] = np.sqrt(ridge) * np.eye(d)
        blocks.append(e)
        rhs.append(np.zeros(d))
    vec_w = np.linalg.lstsq(np.vstack(blocks), np.concatenate(rhs), rcond=None)[0]
    return vec_w.reshape((p1, d)).T


def check(path, tol):
    m = json.load(open(path))
    w_ours = fit(m)
    w_saved = np.array(m["W"], float)
    scale = 1.0 + np.abs(w_ours).max()
    problems = []
    err = np.abs(w_saved - w_ours).max() / scale
    if not err <= tol:
        problems.append("W differs from the NumPy fit by %.3g (relative to 1 + max |W|)" % err)
    constant = int(m.get("descriptor_constant_features", 0))
    c = float(m.get("preprocess", {}).get("coupling_scale", 1.0))
    for t in m.get("test", []):
        phi = np.array(t["phi"], float)
        phi = phi[:len(phi) - constant]
        theta = c * (w_ours @ np.append(phi, 1.0))
        e = np.abs(np.array(t["theta"], float) - theta).max() / (1.0 + np.abs(theta).max())
        if not e <= tol:
            problems.append("test task %d: theta != c W [phi; 1] (%.3g)" % (t["task"], e))
    return problems, err, len(m["train"]), len(m.get("test", []))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("results_dir")
    ap.add_argument("--tol", type=float, default=1e-10)
    args = ap.parse_args()
    files = sorted(glob.glob(os.path.join(args.results_dir, "models", "descriptor_ridge_trial*.json")))
    if not files:
        print("check_descriptor_ridge: no models/descriptor_ridge_trial*.json under %s" % args.results_dir,
              file=sys.stderr)
        return 1
    bad = 0
    for f in files:
        problems, err, n_train, n_test = check(f, args.tol)
        print("%s: %s (W to %.1e; %d training tasks, %d test tasks)" % (
            os.path.basename(f), "ok" if not problems else "FAILED", err, n_train, n_test))
        for p in problems:
            print("  " + p)
        bad += bool(problems)
    print("%d passed, %d failed" % (len(files) - bad, bad))
    return 1 if bad else 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except (OSError, ValueError, KeyError) as e:
        sys.exit("check_descriptor_ridge: %s" % e)
