#!/usr/bin/env python3
"""Independent re-computation of a supervised tadell run from its raw data.

For a run directory of the supervised family (docs/supervised.md) it reads
config.yaml, the data file it names (relative to --data-root), supervised.csv
(or supervised.csv.gz), summary.json, models/split_trial<r>.json and
models/<method>_trial<r>.json, and recomputes with its own code
(scripts/supervised_check/, NumPy and scikit-learn, written from
docs/supervised_method.md, sections 0-3, not from the C++):

  * the preprocessing of every fit (P1-P3) from the raw training rows of its
    training tasks only, against every model file's "preprocess" block;
  * alpha(t) and Gamma(t) of every task on the transformed rows with the
    penalty mask (intercept unpenalised unless base.penalize_intercept):
    ridge by least squares on the augmented system, logistic by Newton's
    method; cross-checked against scikit-learn's Ridge(alpha = n beta,
    fit_intercept=True) and LogisticRegression(C, fit_intercept=True) on the
    transformed features (fit_intercept=False with the constant column when
    the intercept is penalised);
  * phi(m(t)); rho(t) and the zero-shot mu; the bases L and D in closed form
    from the saved codes at the coupling scale (alpha~ / c); the zero-shot
    codes by scikit-learn's Lasso; theta = c L s; descriptor_ridge's W
    (its normal equations on alpha~ / c) and c W [phi; 1];
  * every score of supervised.csv that the data determine: every learning
    and zero-shot row of the saved models, and every row of single_task,
    pooled, mean, nearest, constant and descriptor_ridge in every fit
    (learning and zero-shot, each n of sample_efficiency, each count of
    tasks_seen). Scores are computed by predicting on the transformed rows
    and undoing the target transform, the run maps its models to the raw
    data by P4 first: the two agree only if P4 is right. (The learners' rows
    of sample_efficiency and tasks_seen are counted, not checked: their
    models are not saved.)
  * with synthetic data (the generator is tadell's own, so the data cannot
    be re-drawn): the bases, codes and theta = c L s from the model files,
    and every theta_error that the saved models determine (learners,
    single_task, mean, nearest, descriptor_ridge, constant) against
    models/truth.json through P4.

Tolerances (max |a - b| / max(1, max |b|), unless said): preprocessing
1e-12 (means relative to the column's s.d.); ridge alpha 1e-9; logistic
alpha 1e-8 (Newton stops at a gradient norm of base.tolerance, 1e-10: the
saved alpha's gradient norm must be at most 1.5 times that, and its Gamma
the Hessian's half at the saved alpha to 1e-12); every Gamma, phi, rho, the
zero-shot mu, theta = c L s 1e-12; L, D in closed form 1e-6 (their normal
equations can be ill-conditioned); zero-shot codes 1e-7; W 1e-8; every score
and theta_error 1e-10; summary.json's sanity block 1e-12; against
scikit-learn's Ridge 1e-8, its LogisticRegression 1e-6 (the first trial's
training tasks). The output lists the count and the largest error of each.

The sanity check (docs/supervised.md, "Checks"): the zero-shot scores of
supervised.csv, per trial the mean over the test tasks of the primary metric
(explained variance, AUC), of every zero-shot method but single_task minus
the constant model's; a method FAILS when the mean difference over the
trials is below 0 with a two-sided sign-flip p < 0.05 (exact up to 20
trials), its noise the standard error of the mean difference. The same rule
runs on summary.json (its `sanity` block is recomputed, and a non-empty
`sanity.failed` fails the run) and on the zero-shot baselines fitted again
by scikit-learn pipelines from the raw data along a preprocessing path of
their own (supervised_check/baselines.py: standardised features and a
centred target fitted on the training tasks' training rows, Ridge or
LogisticRegression with an intercept): pooled, mean, nearest, direct (an
unweighted descriptor ridge) and constant; their scores are reported beside
the run's with the largest per-task difference. Under the default protocol
(standardised features, a centred target, an unpenalised intercept) pooled,
mean, nearest and constant agree with the run to 1e-12 or better; with
`preprocess: none` or a penalised intercept they differ by design, and the
direct ridge differs from a Gamma-weighted descriptor_ridge. With fewer than
6 trials no p reaches 0.05 and the rule cannot fire (said in the output).

Exits 1 on any mismatch or sanity failure, 2 on bad input.

A method named in --allow-worse (e.g. pooled,mean on synthetic tasks, whose
models share no component: there they truly do worse than the constant) is
still tested and printed, as ALLOWED, but does not fail the run.

usage: check_supervised.py RUN_DIR [--data-root DIR] [--no-sklearn-baselines]
                           [--allow-worse M1,M2]
"""
import argparse
import contextlib
import csv
import glob
import gzip
import io
import json
import os
import sys

try:
    import numpy as np
    import sklearn  # noqa: F401
    import yaml
except ImportError as e:  # the first python3 on PATH may lack them: rerun with the system's
    if os.path.exists("/usr/bin/python3") and sys.executable != "/usr/bin/python3":
        os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
    sys.exit("check_supervised: needs numpy, scikit-learn and PyYAML (Debian: python3-numpy "
             "python3-sklearn python3-yaml): %s" % e)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from supervised_check import protocol as pr  # noqa: E402
from supervised_check.sanity import check_sanity  # noqa: E402
from supervised_check.data import Data, phis  # noqa: E402
from supervised_check.fit import DETERMINISTIC, Fit, first_seen, tasks_seen_counts  # noqa: E402

TOL = {"preprocess": 1e-12, "alpha (ridge)": 1e-9, "alpha (logistic)": 1e-8, "Gamma": 1e-12,
       "phi": 1e-12, "rho, zero-shot mu": 1e-12, "theta = c L s": 1e-12, "L, D closed form": 1e-6, "zero-shot code": 1e-7, "W": 1e-8,
       "score": 1e-10, "theta_error": 1e-10, "sanity block": 1e-12, "sklearn Ridge": 1e-8,
       "sklearn LogisticRegression": 1e-6, "|grad J(saved alpha)|": None}
LEARNING = {"single_task", "ella", "tadell", "go_mtl", "tademtl"}
ZERO_SHOT = {"single_task", "tadell", "tademtl", "descriptor_ridge", "pooled", "mean", "nearest",
             "constant"}


def rel(a, b):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if a.shape != b.shape:
        return np.inf
    if a.size == 0:
        return 0.0
    both_nan = np.isnan(a) & np.isnan(b)
    a, b = np.where(both_nan, 0.0, a), np.where(both_nan, 0.0, b)
    return float(np.max(np.abs(a - b)) / max(1.0, float(np.max(np.abs(b)))))


def read_table(run):
    path = os.path.join(run, "supervised.csv")
    if not os.path.exists(path) and os.path.exists(path + ".gz"):
        f = gzip.open(path + ".gz", "rt")
    else:
        f = open(path)
    with f:
        return {(r["experiment"], int(r["trial"]), r["split"], r["task"], r["method"], r["n"],
                 int(r["train_tasks"]), r["metric"]): float(r["value"]) for r in csv.DictReader(f)}


class Checker:
    def __init__(self, run, root):
        self.run, self.problems, self.notes = run, [], []
        self.stats = {k: [0, 0.0] for k in TOL}  # category -> [comparisons, max error]
        self.cfg = yaml.safe_load(open(os.path.join(run, "config.yaml")))
        self.csv_data = self.cfg["data"]["source"] == "csv"
        src = self.cfg["data"]["csv" if self.csv_data else "synthetic"]
        self.problem = src["problem"]
        self.data = Data(self.cfg, root) if self.csv_data else None
        self.table = read_table(run)
        self.summary = json.load(open(os.path.join(run, "summary.json")))
        self.checked_rows = set()
        # Newton stops at |grad| <= base.tolerance; up to rounding of our own evaluation
        self.tol = dict(TOL, **{"|grad J(saved alpha)|": 1.5 * float(self.cfg["base"]["tolerance"])})

    def expect(self, category, what, got, want):
        e = rel(got, want)
        s = self.stats[category]
        s[0] += 1
        s[1] = max(s[1], e) if np.isfinite(e) else np.inf
        if not e <= self.tol[category]:
            self.problems.append("%s: differs by %.3g (tolerance %.0e)" % (what, e, self.tol[category]))

    def at_most(self, category, what, value):
        s = self.stats[category]
        s[0] += 1
        s[1] = max(s[1], value)
        if not value <= self.tol[category]:
            self.problems.append("%s = %.3g > %.3g" % (what, value, self.tol[category]))

    # ---- model files ----
    def check_preprocess(self, where, saved, stats):
        want = stats.as_saved()
        fm, fs = np.asarray(saved["feature_mean"]), np.asarray(saved["feature_scale"])
        self.expect("preprocess", where + " feature_mean (per s.d.)", fm / want["feature_scale"],
                    want["feature_mean"] / want["feature_scale"])
        self.expect("preprocess", where + " feature_scale", fs / want["feature_scale"],
                    np.ones_like(fs))
        self.expect("preprocess", where + " target_mean (per s.d.)",
                    (saved["target_mean"] - want["target_mean"]) / max(stats.c * stats.ys, 1e-300),
                    0.0)
        for k in ("target_scale", "coupling_scale"):
            self.expect("preprocess", where + " " + k, saved[k] / want[k], 1.0)
        if pr.scale_exactly_one(self.cfg, self.problem) and saved["coupling_scale"] != 1.0:
            self.problems.append("%s coupling_scale %r is not exactly 1" % (where, saved["coupling_scale"]))

    def check_learner(self, where, m, fit):
        """A learner's model file against the fit (None: synthetic data, the
        file's own alpha, Gamma and phi)."""
        c = fit.stats.c if fit else m["preprocess"]["coupling_scale"]
        if fit:
            self.check_preprocess(where, m["preprocess"], fit.stats)
        method = m["method"]
        opts = self.cfg.get(method, {})
        lmat = np.array(m["L"])
        pos = {t: i for i, t in enumerate(fit.train)} if fit else {}
        rhos = []
        for t in m["train"]:
            name = t["task_name"]
            if fit:
                self.check_base("%s train %s" % (where, name), fit, pos[name], t["alpha"],
                                t["gamma"])
                self.expect("phi", "%s train %s phi" % (where, name), t["phi"], fit.phi[pos[name]])
            self.expect("theta = c L s", "%s train %s theta = c L s" % (where, name), t["theta"],
                        c * lmat @ np.array(t["s"]))
            if "rho" in t:
                rho = opts.get("rho", "auto")
                base = np.mean(np.diag(np.array(t["gamma"]))) if rho == "auto" else float(rho)
                self.expect("rho, zero-shot mu", "%s train %s rho" % (where, name), t["rho"],
                            float(opts.get("rho_scale", 1)) * base)
                rhos.append(t["rho"])
        triples = [(t["s"], np.array(t["alpha"]) / c, t["gamma"]) for t in m["train"]]
        self.expect("L, D closed form", where + " L", lmat,
                    pr.closed_form(triples, lmat.shape[0], m["k"], m["lambda"]))
        if "D" not in m:
            return
        dmat = np.array(m["D"])
        dtriples = [(t["s"], t["phi"], t["rho"] * np.eye(len(t["phi"]))) for t in m["train"]]
        self.expect("L, D closed form", where + " D", dmat,
                    pr.closed_form(dtriples, dmat.shape[0], m["k"], m["lambda"]))
        if opts.get("zero_shot_mu", "auto") == "auto" and rhos:
            self.expect("rho, zero-shot mu", where + " zero_shot_mu", m["zero_shot_mu"],
                        float(opts["mu"]) / np.mean(rhos))
        for t in m.get("test", []):
            name = t["task_name"]
            if fit:
                self.expect("phi", "%s test %s phi" % (where, name), t["phi"],
                            fit.test_phi[fit.test.index(name)])
            if opts.get("zero_shot_guard", "none") == "none":
                self.expect("zero-shot code", "%s test %s zero-shot code (LASSO)" % (where, name),
                            t["s"], pr.lasso(dmat, np.array(t["phi"]), m["zero_shot_mu"]))
            self.expect("theta = c L s", "%s test %s theta = c L s" % (where, name), t["theta"],
                        c * lmat @ np.array(t["s"]))

    def check_base(self, what, fit, i, alpha, gamma):
        """A saved alpha (c times descriptor_ridge's alpha~ / c) and Gamma against the fit
        of training task i. A logistic alpha is Newton's to a gradient norm of
        base.tolerance, so it is compared to 1e-8, its gradient is required to be
        at most that tolerance (up to rounding), and its Gamma is the Hessian's half
        at the saved alpha itself."""
        mine, my_gamma = fit.fits[i]
        if self.problem == "regression":
            self.expect("alpha (ridge)", what + " alpha", alpha, mine)
            self.expect("Gamma", what + " Gamma", gamma, my_gamma)
            return
        self.expect("alpha (logistic)", what + " alpha", alpha, mine)
        b = self.cfg["base"]
        x, y = fit.parts[i]
        grad, at_saved = pr.logistic_at(x, y, float(b["c"]), bool(b.get("penalize_intercept")),
                                        np.asarray(alpha, float))
        self.expect("Gamma", what + " Gamma (at the saved alpha)", gamma, at_saved)
        self.at_most("|grad J(saved alpha)|", what + " |grad J(alpha)|", float(np.linalg.norm(grad)))

    def check_ridge_file(self, where, m, fit):
        """descriptor_ridge's file: alpha~ / c, Gamma, phi, W, c W [phi; 1]."""
        self.check_preprocess(where, m["preprocess"], fit.stats)
        c = fit.stats.c
        w, const = fit.ridge_w()
        for t in m["train"]:
            i = int(t["task"])
            self.check_base("%s train %s (alpha / c)" % (where, fit.train[i]), fit, i,
                            np.array(t["alpha"]) * c, t["gamma"])
            self.expect("phi", "%s train %s features" % (where, fit.train[i]), t["features"],
                        fit.phi[i][:len(fit.phi[i]) - const])
        self.expect("W", where + " W", m["W"], w)
        saved = np.array(m["W"])
        for t in m.get("test", []):
            q = fit.test_phi[fit.test.index(t["task_name"])]
            self.expect("theta = c L s", "%s test %s theta = c W [phi; 1]" % (where, t["task_name"]),
                        t["theta"], c * (saved @ np.append(q[:len(q) - const], 1.0)))

    def sklearn_cross_check(self, fit):
        """Our base fits are scikit-learn's on the same transformed rows."""
        from sklearn.linear_model import LogisticRegression, Ridge
        b = self.cfg["base"]
        pen = bool(b.get("penalize_intercept", False))
        for (x, y), (alpha, _), name in zip(fit.parts, fit.fits, fit.train):
            xs = x if pen else x[:, :-1]
            if self.problem == "regression":
                m = Ridge(alpha=len(y) * float(b["beta"]), fit_intercept=not pen, tol=1e-14,
                          solver="cholesky")
                cat = "sklearn Ridge"
            else:
                m = LogisticRegression(C=float(b["c"]), fit_intercept=not pen, tol=1e-12,
                                       max_iter=1000, solver="newton-cholesky")
                cat = "sklearn LogisticRegression"
            m.fit(xs, y)
            theta = np.ravel(m.coef_)
            if not pen:
                theta = np.append(theta, np.ravel(m.intercept_)[0])
            self.expect(cat, "task %s: alpha against scikit-learn" % name, alpha, theta)

    # ---- supervised.csv ----
    def want_rows(self, trial, fit, experiment, n_text, learning, zero_shot, files):
        out = {}
        for method in self.cfg["methods"]:
            for split, names, on, models in (
                    ("train", fit.train, learning and method in LEARNING, fit.learning(method)),
                    ("test", fit.test, zero_shot and method in ZERO_SHOT, fit.zero_shot(method))):
                if not on or not names:
                    continue
                if models is None:
                    if method not in files:
                        continue
                    by_name = {t["task_name"]: np.array(t["theta"]) for t in files[method].get(split, [])}
                    models = [by_name[t] for t in names]
                exp = experiment or ("learning" if split == "train" else "zero_shot")
                for name, theta in zip(names, models):
                    for metric, v in fit.scores(name, theta).items():
                        out[(exp, trial, split, name, method, n_text, len(fit.train), metric)] = v
        return out

    def compare_rows(self, want):
        for key, v in want.items():
            if key not in self.table:
                self.problems.append("supervised.csv has no row %s" % (key,))
                continue
            self.checked_rows.add(key)
            cat = "theta_error" if key[-1] == "theta_error" else "score"
            self.expect(cat, "supervised.csv %s" % "/".join(map(str, key)), self.table[key], v)

    def trial_files(self, trial):
        files = {}
        for path in sorted(glob.glob(os.path.join(self.run, "models", "*_trial%d.json" % trial))):
            if not os.path.basename(path).startswith("split_"):
                m = json.load(open(path))
                files[m["method"]] = m
        return files

    def check_trial(self, split):
        trial, cfg = split["trial"], self.cfg
        files = self.trial_files(trial)
        exps = cfg["experiments"]
        if not self.csv_data:
            return self.check_synthetic(trial, files)
        data = self.data
        phi = phis(cfg, data.desc, split["train"] + split["test"], split["train"])
        everyone = list(range(len(split["train"])))
        fit = Fit(cfg, self.problem, data, split, phi, everyone, None)
        for method, m in files.items():
            where = "%s_trial%d.json" % (method, trial)
            if "L" in m:
                self.check_learner(where, m, fit)
            elif "W" in m:
                self.check_ridge_file(where, m, fit)
        if trial == 0:
            self.sklearn_cross_check(fit)
        self.compare_rows(self.want_rows(trial, fit, None, "all", "learning" in exps,
                                         "zero_shot" in exps, files))
        # the other fits save no models: only the methods the data determine
        if "sample_efficiency" in exps:
            for n in cfg["sample_efficiency"]["n"]:
                f = Fit(cfg, self.problem, data, split, phi, everyone, int(n))
                self.compare_rows(self.want_rows(trial, f, "sample_efficiency", str(int(n)),
                                                 True, True, {}))
        if "tasks_seen" in exps:
            for count in tasks_seen_counts(cfg["tasks_seen"]["fractions"], len(everyone)):
                f = Fit(cfg, self.problem, data, split, phi, first_seen(split["stream"], count), None)
                self.compare_rows(self.want_rows(trial, f, "tasks_seen", "all", False, True, {}))

    def check_synthetic(self, trial, files):
        """Synthetic data: the model files and the theta_error they determine."""
        truth = json.load(open(os.path.join(self.run, "models", "truth.json")))["thetas"]
        learners = [m for m in files.values() if "L" in m]
        for m in learners:
            self.check_learner("%s_trial%d.json" % (m["method"], trial), m, None)
        if not learners:
            self.notes.append("trial %d: no learner's model file, no theta_error checked" % trial)
            return
        ref = learners[0]
        stats = pr.Stats.from_saved(ref["preprocess"])
        alphas = {t["task_name"]: np.array(t["alpha"]) for t in ref["train"]}
        phi = {t["task_name"]: np.array(t["phi"]) for t in ref["train"]}
        models = {m["method"]: ({t["task_name"]: np.array(t["theta"]) for t in m["train"]}
                                if "L" in m else {},
                                {t["task_name"]: np.array(t["theta"]) for t in m.get("test", [])})
                  for m in files.values()}
        if "descriptor_ridge" in files:
            self.check_ridge_synthetic(files["descriptor_ridge"], stats.c, trial)
        for m in files.values():
            self.check_preprocess_equal(m, ref)
        # the test tasks' phi from any file with zero-shot models
        with_test = [m for m in files.values() if m.get("test")]
        test_phi = {t["task_name"]: np.array(t["phi"]) for t in with_test[0]["test"]} if with_test else {}
        mean = np.mean(list(alphas.values()), axis=0)
        names = list(alphas)
        zero = {"mean": {t: mean for t in test_phi},
                "nearest": {t: alphas[names[pr.nearest([phi[n] for n in names], q)]]
                            for t, q in test_phi.items()}}
        if self.problem == "regression" and pr.preprocess_options(self.cfg)[1] != "none":
            const = np.zeros(len(mean))  # the mean of y~ is 0 up to rounding
            zero["constant"] = {t: const for t in test_phi}
        want = {}

        def add(exp, split, method, by_name):
            for name, theta in by_name.items():
                raw = pr.raw_model(stats, theta)
                star = np.array(truth[name])
                want[(exp, trial, split, name, method, "all", len(names), "theta_error")] = (
                    np.linalg.norm(raw - star) / np.linalg.norm(star))

        exps = self.cfg["experiments"]
        for method, (train, tst) in models.items():
            if "learning" in exps and method in LEARNING:
                add("learning", "train", method, train)
            if "zero_shot" in exps:
                add("zero_shot", "test", method, tst)
        if "learning" in exps and "single_task" in self.cfg["methods"]:
            add("learning", "train", "single_task", alphas)
        for method, by_name in zero.items():
            if "zero_shot" in exps and method in self.cfg["methods"]:
                add("zero_shot", "test", method, by_name)
        self.compare_rows(want)

    def check_ridge_synthetic(self, m, c, trial):
        """descriptor_ridge's W refit from its own saved alpha~ / c, Gamma, phi."""
        o = self.cfg["descriptor_ridge"]
        w = pr.descriptor_ridge([np.array(t["alpha"]) for t in m["train"]],
                                [np.array(t["gamma"]) for t in m["train"]],
                                [np.array(t["features"]) for t in m["train"]],
                                float(o["ridge"]), bool(o["gamma_weighted"]))
        where = "descriptor_ridge_trial%d.json" % trial
        self.expect("W", where + " W", m["W"], w)
        const = int(m.get("descriptor_constant_features", 0))
        for t in m.get("test", []):
            q = np.array(t["phi"])
            self.expect("theta = c L s", "%s test %s theta = c W [phi; 1]" % (where, t["task_name"]),
                        t["theta"], c * (np.array(m["W"]) @ np.append(q[:len(q) - const], 1.0)))

    def check_preprocess_equal(self, m, ref):
        for k in ("feature_mean", "feature_scale", "target_mean", "target_scale", "coupling_scale"):
            if m["preprocess"][k] != ref["preprocess"][k]:
                self.problems.append("trial %s: %s's preprocess %s differs from %s's" % (
                    m["trial"], m["method"], k, ref["method"]))
        self.stats["preprocess"][0] += 1

    def run_all(self):
        splits = sorted(glob.glob(os.path.join(self.run, "models", "split_trial*.json")))
        if not splits:
            raise ValueError("no models/split_trial*.json under %s (a committed run keeps none: "
                             "scripts/recreate_models.sh recreates them)" % self.run)
        for sp in splits:
            self.check_trial(json.load(open(sp)))
        rest = [k for k in self.table if k not in self.checked_rows]
        learners = [k for k in rest if k[4] not in DETERMINISTIC and k[0] in (
            "sample_efficiency", "tasks_seen")]
        if self.csv_data:
            other = [k for k in rest if k not in learners]
            for k in other[:5]:
                self.problems.append("supervised.csv row not re-computed: %s" % (k,))
            if len(other) > 5:
                self.problems.append("... %d rows more not re-computed" % (len(other) - 5))
        self.notes.append("%d of %d rows of supervised.csv re-computed%s" % (
            len(self.checked_rows), len(self.table),
            "; the other %d are the learners' sample_efficiency and tasks_seen rows (their models "
            "are not saved)" % len(learners) if self.csv_data else
            " (synthetic data: the theta_error rows the saved models determine)"))
        return splits


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run_dir")
    ap.add_argument("--data-root", default=".",
                    help="directory the config's data paths are relative to (default: .)")
    ap.add_argument("--no-sklearn-baselines", action="store_true",
                    help="skip the zero-shot baselines refitted by scikit-learn pipelines")
    ap.add_argument("--allow-worse", default="", metavar="M1,M2",
                    help="zero-shot methods whose sanity failure is expected (printed as ALLOWED, "
                         "not counted): e.g. pooled,mean on tasks without a shared model")
    args = ap.parse_args()
    if not os.path.isdir(args.run_dir):
        print("check_supervised: %s: no such directory" % args.run_dir, file=sys.stderr)
        return 2
    c = Checker(args.run_dir, args.data_root)
    splits = c.run_all()
    sanity_text = io.StringIO()  # printed after the table, which counts its comparisons
    with contextlib.redirect_stdout(sanity_text):
        results = check_sanity(c, not args.no_sklearn_baselines)
    print("check_supervised: %s (%s, %s data, %d trials)" % (
        args.run_dir, c.problem, "csv" if c.csv_data else "synthetic", len(splits)))
    print("  %-27s %11s %10s %9s" % ("comparison", "count", "max error", "tolerance"))
    for k, (n, e) in c.stats.items():
        if n:
            print("  %-27s %11d %10.1e %9.1e" % (k, n, e, c.tol[k]))
    for note in c.notes:
        print("  " + note)
    sys.stdout.write(sanity_text.getvalue())
    allowed = {m for m in args.allow_worse.split(",") if m}
    failures = []
    for m, text in results:
        if m in allowed:
            print("  ALLOWED (--allow-worse) " + text)
        else:
            failures.append(text)
    for p in c.problems[:50]:
        print("  MISMATCH " + p)
    for f in failures:
        print("  " + f)
    total = sum(n for n, _ in c.stats.values())
    print("check_supervised: %s: %d comparisons, %d mismatches, %d sanity failures" % (
        args.run_dir, total, len(c.problems), len(failures)))
    return 1 if c.problems or failures else 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except (OSError, ValueError, KeyError) as e:
        print("check_supervised: %s" % e, file=sys.stderr)
        sys.exit(2)
