#!/usr/bin/env python3
"""Independent re-computation of a supervised tadell run from its data.

For a run directory of the supervised family (docs/supervised.md) it reads
config.yaml, the data file it names, models/split_trial<r>.json (each
task's training and evaluation rows) and models/<method>_trial<r>.json, and
recomputes with its own code (NumPy; scikit-learn where said):
  * the data: features, targets and descriptors from the CSV file and the
    config's column names, ranges, aggregates and standardisation;
  * alpha(t) and Gamma(t) of every training task from its training rows:
    ridge in closed form (numpy.linalg.lstsq on the augmented system);
    L2-logistic regression by iteratively reweighted least squares, and a
    cross-check of its optimum with scikit-learn's LogisticRegression at C;
  * phi(m(t)) from the descriptors (standardised over the trial's training
    tasks, then the constant feature);
  * the bases in closed form from the saved codes:
    vec(L) = (sum_t (s s') kron Gamma / T + lambda I)^-1 sum_t vec(Gamma alpha s') / T,
    and D likewise with phi and rho I;
  * the zero-shot codes with an independent LASSO (scikit-learn's Lasso,
    coordinate descent; min ||phi - D s||^2 + mu0 ||s||_1 is its objective
    with alpha = mu0 / (2 dm)), and theta = L s;
  * every learning and zero-shot score of supervised.csv (n = all) from the
    saved models and the evaluation rows: RMSE, explained variance, AUC,
    accuracy.
Synthetic data come from tadell's own random streams; for them the bases,
the codes and every model's theta_error against models/truth.json are
checked. Exits non-zero on any mismatch.

usage: check_supervised.py RUN_DIR [--tol 1e-8] [--data-root DIR]
"""
import argparse
import csv
import glob
import gzip
import json
import os
import re
import sys

try:
    import numpy as np
    import yaml
except ImportError as e:  # pragma: no cover
    sys.exit("check_supervised: needs numpy and PyYAML (Debian: python3-numpy python3-yaml; "
             "run with /usr/bin/python3): %s" % e)


def expand(names):
    """x1..x3 -> x1, x2, x3 (keeping the width of the first number)."""
    out = []
    for n in names:
        m = re.fullmatch(r"(.*?)(\d+)\.\.(.*?)(\d+)", n)
        if m and m.group(1) == m.group(3):
            width = len(m.group(2)) if m.group(2).startswith("0") else 1
            for i in range(int(m.group(2)), int(m.group(4)) + 1):
                out.append("%s%0*d" % (m.group(1), width, i))
        else:
            agg = re.fullmatch(r"(mean|std|min|max)\((.*)\)", n)
            if agg and ".." in agg.group(2):
                out += ["%s(%s)" % (agg.group(1), c) for c in expand([agg.group(2)])]
            else:
                out.append(n)
    return out


def read_csv(path):
    opener = gzip.open if open(path, "rb").read(2) == b"\x1f\x8b" else open
    with opener(path, "rt") as f:
        rows = [r for r in csv.reader(f) if r and any(c.strip() for c in r)]
    header = [h.strip() for h in rows[0]]
    return header, [[c.strip() for c in r] for r in rows[1:]]


def load_data(cfg, root):
    """tasks: name -> (X with the constant column, y, descriptor), in file order."""
    c = cfg["data"]["csv"]
    header, rows = read_csv(os.path.join(root, c["file"]))
    col = {h: i for i, h in enumerate(header)}
    features = expand(c["features"])
    tasks = {}
    for r in rows:
        tasks.setdefault(r[col[c["task"]]], []).append(r)
    x = {t: np.array([[float(r[col[f]]) for f in features] for r in rs]) for t, rs in tasks.items()}
    y = {t: np.array([float(r[col[c["target"]]]) for r in rs]) for t, rs in tasks.items()}
    desc = {t: [] for t in tasks}
    for entry in expand(c["descriptor"]):
        agg = re.fullmatch(r"(mean|std|min|max)\((.*)\)", entry)
        for t, rs in tasks.items():
            if entry == "rows":
                desc[t].append(float(len(rs)))
            elif agg:
                v = np.array([float(r[col[agg.group(2)]]) for r in rs])
                desc[t].append(float({"mean": np.mean, "std": np.std, "min": np.min,
                                      "max": np.max}[agg.group(1)](v)))
            else:
                desc[t].append(float(rs[0][col[entry]]))
    if c.get("descriptor_file"):
        dh, drows = read_csv(os.path.join(root, c["descriptor_file"]))
        dcol = {h: i for i, h in enumerate(dh)}
        by_task = {r[dcol[c["task"]]]: r for r in drows}
        for t in tasks:
            for name in expand(c["descriptor_columns"]):
                desc[t].append(float(by_task[t][dcol[name]]))
    desc = {t: np.array(v) for t, v in desc.items()}
    if c.get("standardize"):
        allx = np.vstack([x[t] for t in tasks])
        mean, std = allx.mean(axis=0), allx.std(axis=0)
        std[std == 0] = 1.0
        x = {t: (v - mean) / std for t, v in x.items()}
        alld = np.vstack([desc[t] for t in tasks])
        dmean, dstd = alld.mean(axis=0), alld.std(axis=0)
        dstd[dstd == 0] = 1.0
        desc = {t: (v - dmean) / dstd for t, v in desc.items()}
    x = {t: np.hstack([v, np.ones((v.shape[0], 1))]) for t, v in x.items()}
    return x, y, desc


def ridge(x, y, beta):
    n, d = x.shape
    a = np.vstack([x / np.sqrt(n), np.sqrt(beta) * np.eye(d)])
    b = np.concatenate([y / np.sqrt(n), np.zeros(d)])
    alpha = np.linalg.lstsq(a, b, rcond=None)[0]
    return alpha, x.T @ x / n + beta * np.eye(d)


def logistic(x, y, c):
    """IRLS for (1/n) sum log(1 + exp(-y~ theta'x)) + ||theta||^2 / (2 C n)."""
    n, d = x.shape
    theta = np.zeros(d)
    for _ in range(200):
        p = 1.0 / (1.0 + np.exp(-(x @ theta)))
        grad = x.T @ (p - y) / n + theta / (c * n)
        hess = (x.T * (p * (1 - p))) @ x / n + np.eye(d) / (c * n)
        step = np.linalg.solve(hess, grad)
        theta -= step
        if np.max(np.abs(step)) < 1e-15 * (1 + np.max(np.abs(theta))):
            break
    p = 1.0 / (1.0 + np.exp(-(x @ theta)))
    return theta, (x.T * (p * (1 - p))) @ x / (2 * n) + np.eye(d) / (2 * c * n)


def phis(cfg, desc, names, train_names):
    d = cfg["descriptor"]
    tr = np.vstack([desc[t] for t in train_names])
    mean, std = np.zeros(tr.shape[1]), np.ones(tr.shape[1])
    if d["transform"] == "standardize":
        mean, std = tr.mean(axis=0), tr.std(axis=0)
        std[std == 0] = 1.0
    out = [(desc[t] - mean) / std for t in names]
    if d["constant"] != 0:
        out = [np.append(v, d["constant"]) for v in out]
    return out


def closed_form(triples, rows, k, lam):
    t = len(triples)
    a = lam * np.eye(rows * k)
    b = np.zeros(rows * k)
    for s, beta, w in triples:
        s, beta, w = np.asarray(s), np.asarray(beta), np.asarray(w)
        a += np.kron(np.outer(s, s), w) / t
        b += (w @ np.outer(beta, s)).reshape(-1, order="F") / t
    return np.linalg.solve(a, b).reshape(rows, k, order="F")


def lasso(dmat, phi, mu0):
    dm = dmat.shape[0]
    try:
        from sklearn.linear_model import Lasso
    except ImportError:
        return coordinate_descent(dmat, phi, mu0)
    if mu0 == 0:
        return np.linalg.lstsq(dmat, phi, rcond=None)[0]
    import warnings
    m = Lasso(alpha=mu0 / (2 * dm), fit_intercept=False, tol=1e-14, max_iter=200000)
    with warnings.catch_warnings():  # a duality gap of 1e-15 is "not converged" at tol 1e-14
        warnings.simplefilter("ignore")
        m.fit(dmat, phi)
    return m.coef_


def coordinate_descent(dmat, phi, mu0):
    s = np.zeros(dmat.shape[1])
    col = (dmat ** 2).sum(axis=0)
    for _ in range(100000):
        old = s.copy()
        for j in range(len(s)):
            r = phi - dmat @ s + dmat[:, j] * s[j]
            z = 2 * dmat[:, j] @ r
            s[j] = np.sign(z) * max(abs(z) - mu0, 0) / (2 * col[j]) if col[j] > 0 else 0
        if np.max(np.abs(s - old)) < 1e-16:
            break
    return s


def scores(problem, x, y, theta):
    if problem == "regression":
        yhat = x @ theta
        mse = np.mean((y - yhat) ** 2)
        var = np.var(y)
        return {"rmse": np.sqrt(mse), "explained_variance": 1 - mse / var if var > 0 else np.nan}
    p = 1.0 / (1.0 + np.exp(-(x @ theta)))
    pos, neg = p[y > 0.5], p[y <= 0.5]
    wins = sum(np.sum(q > neg) + 0.5 * np.sum(q == neg) for q in pos)
    auc = wins / (len(pos) * len(neg)) if len(pos) and len(neg) else np.nan
    return {"auc": auc, "accuracy": np.mean((p >= 0.5) == (y > 0.5))}


def rel(a, b):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return float(np.max(np.abs(a - b)) / max(1.0, float(np.max(np.abs(b)))))


class Checker:
    def __init__(self, run, tol, root):
        self.run, self.tol, self.problems, self.checked = run, tol, [], 0
        self.cfg = yaml.safe_load(open(os.path.join(run, "config.yaml")))
        self.csv_data = self.cfg["data"]["source"] == "csv"
        self.problem = (self.cfg["data"]["csv"] if self.csv_data
                        else self.cfg["data"]["synthetic"])["problem"]
        if self.csv_data:
            self.x, self.y, self.desc = load_data(self.cfg, root)

    def expect(self, what, got, want, tol=None):
        self.checked += 1
        e = rel(got, want)
        if not e <= (tol or self.tol):
            self.problems.append("%s: differs by %.3g" % (what, e))

    def base_fit(self, name, rows):
        x, y = self.x[name][rows], self.y[name][rows]
        b = self.cfg["base"]
        return ridge(x, y, b["beta"]) if self.problem == "regression" else logistic(x, y, b["c"])

    def check_model(self, path, split):
        m = json.load(open(path))
        where = os.path.basename(path)
        if "L" not in m:
            return
        lmat = np.array(m["L"])
        train_names = split["train"]
        if self.csv_data:
            want_phi = phis(self.cfg, self.desc, train_names, train_names)
        for t in m["train"]:
            name = t["task_name"]
            if self.csv_data:
                alpha, gamma = self.base_fit(name, split["rows"][name]["train"])
                self.expect("%s train %s alpha" % (where, name), t["alpha"], alpha)
                self.expect("%s train %s Gamma" % (where, name), t["gamma"], gamma)
                self.expect("%s train %s phi" % (where, name), t["phi"],
                            want_phi[train_names.index(name)])
            self.expect("%s train %s theta = L s" % (where, name), t["theta"], lmat @ t["s"])
        triples = [(t["s"], t["alpha"], t["gamma"]) for t in m["train"]]
        self.expect("%s L (closed form)" % where, lmat,
                    closed_form(triples, lmat.shape[0], m["k"], m["lambda"]), 1e-6)
        if "D" in m:
            dmat = np.array(m["D"])
            dtriples = [(t["s"], t["phi"], t["rho"] * np.eye(len(t["phi"]))) for t in m["train"]]
            self.expect("%s D (closed form)" % where, dmat,
                        closed_form(dtriples, dmat.shape[0], m["k"], m["lambda"]), 1e-6)
            if self.csv_data:
                want_test = phis(self.cfg, self.desc, split["test"], train_names)
            for t in m.get("test", []):
                name = t["task_name"]
                if self.csv_data:
                    self.expect("%s test %s phi" % (where, name), t["phi"],
                                want_test[split["test"].index(name)])
                s = lasso(dmat, np.array(t["phi"]), m["zero_shot_mu"])
                self.expect("%s test %s zero-shot code (independent LASSO)" % (where, name),
                            t["s"], s)
                self.expect("%s test %s zero-shot theta = L s" % (where, name), t["theta"],
                            lmat @ np.array(t["s"]))

    def check_scores(self, trial, split, models):
        """supervised.csv's learning and zero-shot scores of the saved models."""
        want = {}
        for method, m in models.items():
            for part, exp in (("train", "learning"), ("test", "zero_shot")):
                for t in m.get(part, []):
                    name = t["task_name"]
                    rows = split["rows"][name]["eval"]
                    for metric, v in scores(self.problem, self.x[name][rows], self.y[name][rows],
                                            np.array(t["theta"])).items():
                        want[(exp, method, name, metric)] = v
        with open(os.path.join(self.run, "supervised.csv")) as f:
            for r in csv.DictReader(f):
                key = (r["experiment"], r["method"], r["task"], r["metric"])
                if int(r["trial"]) == trial and r["n"] == "all" and key in want:
                    self.expect("supervised.csv trial %d %s" % (trial, "/".join(key)),
                                float(r["value"]), want.pop(key), 1e-10)
        for key in want:
            self.problems.append("supervised.csv trial %d has no row %s" % (trial, "/".join(key)))

    def check_truth(self, trial, models):
        """Synthetic data: supervised.csv's theta_error of the saved models
        against models/truth.json's theta*."""
        path = os.path.join(self.run, "models", "truth.json")
        if not os.path.exists(path):
            return
        truth = {t: np.array(v) for t, v in json.load(open(path))["thetas"].items()}
        want = {}
        for method, m in models.items():
            for part, exp in (("train", "learning"), ("test", "zero_shot")):
                for t in m.get(part, []):
                    star = truth[t["task_name"]]
                    want[(exp, method, t["task_name"])] = (
                        np.linalg.norm(np.array(t["theta"]) - star) / np.linalg.norm(star))
        with open(os.path.join(self.run, "supervised.csv")) as f:
            for r in csv.DictReader(f):
                key = (r["experiment"], r["method"], r["task"])
                if (int(r["trial"]) == trial and r["n"] == "all" and r["metric"] == "theta_error"
                        and key in want):
                    self.expect("theta_error trial %d %s" % (trial, "/".join(key)),
                                float(r["value"]), want.pop(key), 1e-10)
        for key in want:
            self.problems.append("supervised.csv trial %d has no theta_error %s"
                                 % (trial, "/".join(key)))

    def run_all(self):
        splits = sorted(glob.glob(os.path.join(self.run, "models", "split_trial*.json")))
        if not splits:
            raise ValueError("no models/split_trial*.json under %s" % self.run)
        for sp in splits:
            split = json.load(open(sp))
            trial = split["trial"]
            models = {}
            for path in sorted(glob.glob(os.path.join(self.run, "models", "*_trial%d.json" % trial))):
                if os.path.basename(path).startswith("split_"):
                    continue
                self.check_model(path, split)
                m = json.load(open(path))
                if "L" in m:
                    models[m["method"]] = m
            if self.csv_data:
                self.check_scores(trial, split, models)
            else:
                self.check_truth(trial, models)
        return splits


def sklearn_cross_check(checker):
    """Our logistic optimum is scikit-learn's at the same C (the scaling of docs/supervised.md)."""
    if checker.problem != "classification" or not checker.csv_data:
        return
    try:
        from sklearn.linear_model import LogisticRegression
    except ImportError:
        print("check_supervised: scikit-learn missing, its cross-check skipped")
        return
    split = json.load(open(sorted(glob.glob(os.path.join(checker.run, "models",
                                                         "split_trial*.json")))[0]))
    name = split["train"][0]
    rows = split["rows"][name]["train"]
    ours, _ = checker.base_fit(name, rows)
    lr = LogisticRegression(C=checker.cfg["base"]["c"], fit_intercept=False, tol=1e-10,
                            max_iter=1000, solver="newton-cholesky")
    lr.fit(checker.x[name][rows], checker.y[name][rows])
    checker.expect("logistic optimum vs scikit-learn (task %s)" % name, ours, lr.coef_[0], 1e-5)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run_dir")
    ap.add_argument("--tol", type=float, default=1e-8)
    ap.add_argument("--data-root", default=".",
                    help="directory the config's data paths are relative to (default: .)")
    args = ap.parse_args()
    if not os.path.isdir(args.run_dir):
        print("check_supervised: %s: no such directory" % args.run_dir, file=sys.stderr)
        return 2
    c = Checker(args.run_dir, args.tol, args.data_root)
    splits = c.run_all()
    sklearn_cross_check(c)
    for p in c.problems[:50]:
        print("  " + p)
    print("check_supervised: %s: %d trials, %d comparisons, %d mismatches%s"
          % (args.run_dir, len(splits), c.checked, len(c.problems),
             "" if c.csv_data else " (synthetic data: bases, codes and theta_error)"))
    return 1 if c.problems else 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except (OSError, ValueError, KeyError) as e:
        sys.exit("check_supervised: %s" % e)
