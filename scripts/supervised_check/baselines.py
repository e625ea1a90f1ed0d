"""The zero-shot baselines by scikit-learn from the raw data, along a
preprocessing path of its own, and the sanity rule.

The path (deliberately not the run's, whatever its `preprocess` and `base`
sections say): a Pipeline of StandardScaler and Ridge (regression, target
centred by a TransformedTargetRegressor) or LogisticRegression, fitted on the
training tasks' training rows stacked, is the pooled model; its fitted
scaler and target centre then serve every per-task model, Ridge(alpha = n_t
beta) or LogisticRegression(C), each with an unpenalised intercept
(scikit-learn never penalises it); the descriptors are scaled by their own
StandardScaler fitted on the training tasks. From these:

  pooled    the pipeline's own predictions
  mean      the mean of the per-task models' coefficients and intercepts
  nearest   the per-task model of the training task nearest in scaled
            descriptor (the first of equally near ones)
  direct    Ridge(alpha = T ridge) from the scaled descriptors to the
            per-task models (coefficients and intercept), unweighted
  constant  DummyRegressor(mean) / DummyClassifier(prior)

scored by sklearn.metrics (RMSE, r2_score, roc_auc_score of the margins,
accuracy of margin > 0) on the test tasks' evaluation rows.

The sanity rule (the same as summary.json's `sanity`): per trial, the mean
over the test tasks of the primary metric (explained variance or AUC) of a
model minus the constant model's is one paired difference; a model is
"worse" when the mean of these differences over the trials is below 0 and
the two-sided sign-flip p of that mean is below 0.05 (exact over all 2^n
sign patterns up to 20 trials, else 10,000 random ones). Its noise is the
standard error of that mean; with n trials no p is below 2 / 2^n, so the
rule needs at least 6 trials to fire.
"""
import warnings

import numpy as np

SANITY_P = 0.05


def sign_flip_p(d, tolerance=1e-12, samples=10000):
    """Two-sided sign-flip p of mean(d) = 0: the share of sign patterns whose
    mean is at least |mean(d)| (less a tolerance) in absolute value."""
    d = np.asarray(d, dtype=float)
    n = len(d)
    if n == 0:
        return np.nan
    thr = abs(d.mean()) - tolerance
    if n <= 20:
        count = 0
        bits = np.arange(n)
        for start in range(0, 1 << n, 1 << 16):
            ids = np.arange(start, min(start + (1 << 16), 1 << n))
            signs = 1 - 2 * ((ids[:, None] >> bits[None, :]) & 1)
            count += int(np.sum(np.abs(signs @ d / n) >= thr))
        return count / float(1 << n)
    rng = np.random.default_rng(0)
    signs = rng.choice([-1.0, 1.0], size=(samples, n))
    return (1 + int(np.sum(np.abs(signs @ d / n) >= thr))) / (samples + 1.0)


def sanity(per_trial, reference="constant"):
    """per_trial: method -> {trial: mean primary metric}. For every method
    but the reference: (difference, s.e., p, worse, trials)."""
    out = {}
    ref = per_trial[reference]
    for m, v in per_trial.items():
        if m in (reference, "single_task"):
            continue
        trials = sorted(set(v) & set(ref))
        d = np.array([v[r] - ref[r] for r in trials])
        se = float(d.std(ddof=1) / np.sqrt(len(d))) if len(d) > 1 else np.nan
        p = sign_flip_p(d)
        out[m] = {"difference": float(d.mean()), "se": se, "p": p, "n": len(d),
                  "worse": bool(d.mean() < 0 and p < SANITY_P)}
    return out


def _metrics(problem, y, z):
    from sklearn.metrics import accuracy_score, mean_squared_error, r2_score, roc_auc_score
    if problem == "regression":
        return {"rmse": float(np.sqrt(mean_squared_error(y, z))),
                "explained_variance": float(r2_score(y, z, force_finite=False))}
    auc = float(roc_auc_score(y, z)) if 0 < y.sum() < len(y) else np.nan
    return {"auc": auc, "accuracy": float(accuracy_score(y, (z > 0).astype(float)))}


def sklearn_zero_shot(cfg, problem, data, split):
    """{method: {test task: scores}} of pooled, mean, nearest, direct and
    constant by the path of the module docstring."""
    from sklearn.compose import TransformedTargetRegressor
    from sklearn.dummy import DummyClassifier, DummyRegressor
    from sklearn.linear_model import LogisticRegression, Ridge
    from sklearn.pipeline import make_pipeline
    from sklearn.preprocessing import StandardScaler

    train, test = split["train"], split["test"]
    rows = split["rows"]
    xs = [data.x[t][rows[t]["train"]] for t in train]
    ys = [data.y[t][rows[t]["train"]] for t in train]
    x_all, y_all = np.vstack(xs), np.concatenate(ys)
    base = cfg["base"]

    def learner(n):
        if problem == "regression":
            return Ridge(alpha=n * float(base["beta"]), fit_intercept=True)
        return LogisticRegression(C=float(base["c"]), fit_intercept=True, tol=1e-12,
                                  max_iter=1000, solver="newton-cholesky")

    if problem == "regression":
        pooled = TransformedTargetRegressor(
            regressor=make_pipeline(StandardScaler(), learner(len(y_all))),
            transformer=StandardScaler(with_std=False))
        constant = DummyRegressor(strategy="mean")
    else:
        pooled = make_pipeline(StandardScaler(), learner(len(y_all)))
        constant = DummyClassifier(strategy="prior")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        pooled.fit(x_all, y_all)
        constant.fit(x_all, y_all)
        pipe = pooled.regressor_ if problem == "regression" else pooled
        scaler = pipe.named_steps["standardscaler"]
        centre = float(pooled.transformer_.mean_[0]) if problem == "regression" else 0.0
        models = []
        for x, y in zip(xs, ys):
            m = learner(len(y)).fit(scaler.transform(x), y - centre)
            models.append(np.append(np.ravel(m.coef_), np.ravel(m.intercept_)[0]))
    models = np.array(models)
    dscale = StandardScaler().fit(np.vstack([data.desc[t] for t in train]))
    dtrain = dscale.transform(np.vstack([data.desc[t] for t in train]))
    dtest = dscale.transform(np.vstack([data.desc[t] for t in test]))
    o = cfg.get("descriptor_ridge") or {"ridge": 1.0}
    direct = Ridge(alpha=len(train) * float(o["ridge"]), fit_intercept=True).fit(dtrain, models)
    mean_model = models.mean(axis=0)
    out = {m: {} for m in ("pooled", "mean", "nearest", "direct", "constant")}
    for i, t in enumerate(test):
        x, y = data.x[t][rows[t]["eval"]], data.y[t][rows[t]["eval"]]
        xt = scaler.transform(x)
        near = models[int(np.argmin(np.sum((dtrain - dtest[i]) ** 2, axis=1)))]
        lin = {"mean": mean_model, "nearest": near, "direct": direct.predict(dtest[i:i + 1])[0]}
        if problem == "regression":
            z = {m: centre + xt @ th[:-1] + th[-1] for m, th in lin.items()}
            z["pooled"], z["constant"] = pooled.predict(x), constant.predict(x)
        else:
            z = {m: xt @ th[:-1] + th[-1] for m, th in lin.items()}
            z["pooled"] = pooled.decision_function(x)
            prior = constant.predict_proba(x)[:, 1]
            z["constant"] = np.log(prior / (1 - prior))
        for m in out:
            out[m][t] = _metrics(problem, y, z[m])
    return out
