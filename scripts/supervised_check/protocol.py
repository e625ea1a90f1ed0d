"""The supervised protocol of docs/supervised_method.md, sections 0-3,
written from its equations with NumPy (and scikit-learn where said), not
from the C++ code:

  P1-P3  the statistics of a fit from its raw training rows (plain
         numpy.mean / numpy.std over the stacked rows), the transform, and
         the coupling scale c = sd(y~) computed on the transformed target;
  P4     the raw model of a model of the transformed data (used for the
         synthetic truth; scores are computed by predicting on the
         transformed rows and undoing the target transform instead, so that
         P4 as the run applies it is checked by the scores);
  S1-S2  ridge with the penalty mask P by least squares on the augmented
         system [X / sqrt(n); sqrt(beta) P], not the normal equations;
  S3-S5  L2-logistic regression with the mask by Newton's method with
         step halving;
  S6-S9  the metrics (AUC by comparing every positive with every negative);
  S10-S14 the zero-shot baselines; the closed-form bases; the LASSO by
         scikit-learn's coordinate descent.
"""
import warnings

import numpy as np


class Stats:
    """The statistics of one fit (Eqs. P1-P3)."""

    def __init__(self, feature_mean, feature_scale, target_mean, target_scale, coupling):
        self.fm, self.fs = feature_mean, feature_scale
        self.ym, self.ys, self.c = target_mean, target_scale, coupling

    @classmethod
    def from_saved(cls, block):
        """From a model file's "preprocess" block."""
        return cls(np.asarray(block["feature_mean"], float), np.asarray(block["feature_scale"], float),
                   block["target_mean"], block["target_scale"], block["coupling_scale"])

    def as_saved(self):
        """The model files' "preprocess" block."""
        return {"feature_mean": self.fm, "feature_scale": self.fs, "target_mean": self.ym,
                "target_scale": self.ys, "coupling_scale": self.c}


def preprocess_options(cfg):
    p = cfg.get("preprocess") or {}
    return p.get("features", "standardize"), p.get("target", "center")


def fit_stats(cfg, problem, parts):
    """Eqs. P1-P3 from the raw training parts [(X, y), ...] of one fit."""
    features, target = preprocess_options(cfg)
    x = np.vstack([p[0] for p in parts])
    y = np.concatenate([p[1] for p in parts])
    d = x.shape[1]
    fm, fs = np.zeros(d), np.ones(d)
    if features == "standardize":
        fm = x.mean(axis=0)
        varies = x.max(axis=0) > x.min(axis=0)
        fs = np.where(varies, x.std(axis=0), 1.0)
    ym, ys, c = 0.0, 1.0, 1.0
    if problem == "regression":
        varies = y.max() > y.min()
        if target in ("center", "standardize"):
            ym = float(y.mean())
        if target == "standardize" and varies:
            ys = float(y.std())
        yt = (y - ym) / ys
        # P3 by its definition: the s.d. of the transformed target (1 when
        # it does not vary). For standardize the docs promise exactly 1;
        # scale_exactly_one() says whether that is the run's.
        c = float(yt.std()) if varies else 1.0
    return Stats(fm, fs, ym, ys, c)


def scale_exactly_one(cfg, problem):
    return problem == "classification" or preprocess_options(cfg)[1] == "standardize"


def transform(stats, x, y, problem):
    """P1-P2: (X~ with the constant column appended, y~)."""
    xt = np.hstack([(x - stats.fm) / stats.fs, np.ones((x.shape[0], 1))])
    yt = (y - stats.ym) / stats.ys if problem == "regression" else y
    return xt, yt


def predictions(stats, xt, theta, problem):
    """The raw prediction of a model theta~ of the transformed data on the
    transformed rows: m_y + s_y X~ theta~ (regression), the margins X~ theta~."""
    z = xt @ theta
    return stats.ym + stats.ys * z if problem == "regression" else z


def raw_model(stats, theta):
    """Eq. P4."""
    w = theta[:-1] / stats.fs
    return np.append(stats.ys * w, stats.ym + stats.ys * (theta[-1] - w @ stats.fm))


def mask(p, penalize_intercept):
    m = np.ones(p)
    if not penalize_intercept:
        m[-1] = 0.0
    return m


def ridge(x, y, beta, penalize_intercept):
    """S1-S2: alpha by least squares on [X / sqrt(n); sqrt(beta P)], Gamma."""
    n, p = x.shape
    pm = mask(p, penalize_intercept)
    a = np.vstack([x / np.sqrt(n), np.diag(np.sqrt(beta * pm))])
    b = np.concatenate([y / np.sqrt(n), np.zeros(p)])
    alpha = np.linalg.lstsq(a, b, rcond=None)[0]
    return alpha, x.T @ x / n + beta * np.diag(pm)


def logistic_at(x, y, c, penalize_intercept, theta):
    """S4-S5 at theta: (grad J, Gamma = hess J / 2)."""
    n, p = x.shape
    pm = mask(p, penalize_intercept)
    q = 0.5 * (1.0 + np.tanh(0.5 * (x @ theta)))  # sigmoid, without overflow
    grad = x.T @ (q - y) / n + pm * theta / (c * n)
    return grad, ((x.T * (q * (1 - q))) @ x / n + np.diag(pm) / (c * n)) / 2


def logistic(x, y, c, penalize_intercept):
    """S3-S5: Newton's method with step halving on
    (1/n) sum log(1 + exp(-y~ theta'x)) + theta' P theta / (2 C n)."""
    n, p = x.shape
    pm = mask(p, penalize_intercept)
    ys = 2.0 * y - 1.0

    def value(t):
        return np.mean(np.logaddexp(0.0, -ys * (x @ t))) + (pm * t) @ t / (2 * c * n)

    theta = np.zeros(p)
    for _ in range(500):
        grad, half_hess = logistic_at(x, y, c, penalize_intercept, theta)
        step = np.linalg.solve(2 * half_hess, grad)
        t, v = 1.0, value(theta)
        while t > 1e-12 and value(theta - t * step) > v - 1e-4 * t * (grad @ step):
            t *= 0.5
        theta = theta - t * step
        if np.max(np.abs(t * step)) <= 1e-15 * (1 + np.max(np.abs(theta))):
            break
    return theta, logistic_at(x, y, c, penalize_intercept, theta)[1]


def base_fit(cfg, problem, x, y):
    b = cfg["base"]
    pen = bool(b.get("penalize_intercept", False))
    if problem == "regression":
        return ridge(x, y, float(b["beta"]), pen)
    return logistic(x, y, float(b["c"]), pen)


def constant_model(problem, ys, p):
    """S14 of the transformed training targets `ys` (stacked)."""
    theta = np.zeros(p)
    if problem == "regression":
        theta[-1] = np.mean(ys)
    else:
        r = np.mean(ys)
        theta[-1] = np.log(r / (1 - r))
    return theta


def nearest(train_phi, phi):
    """S11: the index of the nearest training descriptor (the first of equals)."""
    dist = [float(np.sum((np.asarray(q) - phi) ** 2)) for q in train_phi]
    return int(np.argmin(dist))


def descriptor_ridge(alphas, gammas, feats, ridge_weight, weighted):
    """docs/method.md, section 4.9: W = argmin (1/T) sum_t ||a_t - W x_t||^2_{A_t}
    + ridge ||W_phi||^2, x_t = [phi(t) without its constant feature; 1], by
    its normal equations in vec(W) (columns stacked)."""
    t_count, p = len(alphas), len(alphas[0])
    q = len(feats[0]) + 1
    lhs = np.zeros((p * q, p * q))
    rhs = np.zeros(p * q)
    for a, g, f in zip(alphas, gammas, feats):
        xt = np.append(f, 1.0)
        w = g if weighted else np.eye(p)
        lhs += np.kron(np.outer(xt, xt), w) / t_count
        rhs += (w @ np.outer(a, xt)).reshape(-1, order="F") / t_count
    pen = np.ones(q)
    pen[-1] = 0.0
    lhs += ridge_weight * np.diag(np.repeat(pen, p))
    return np.linalg.solve(lhs, rhs).reshape(p, q, order="F")


def closed_form(triples, rows, k, lam):
    """vec(L) = (sum_t (s s') kron W / T + lambda I)^-1 sum_t vec(W beta s') / T."""
    t = len(triples)
    a = lam * np.eye(rows * k)
    b = np.zeros(rows * k)
    for s, beta, w in triples:
        s, beta, w = np.asarray(s), np.asarray(beta), np.asarray(w)
        a += np.kron(np.outer(s, s), w) / t
        b += (w @ np.outer(beta, s)).reshape(-1, order="F") / t
    return np.linalg.solve(a, b).reshape(rows, k, order="F")


def lasso(dmat, phi, mu0):
    """argmin ||phi - D s||^2 + mu0 ||s||_1 by scikit-learn's Lasso
    (its objective (1/(2 dm)) ||phi - D s||^2 + alpha ||s||_1, alpha = mu0 / (2 dm))."""
    from sklearn.linear_model import Lasso
    if mu0 == 0:
        return np.linalg.lstsq(dmat, phi, rcond=None)[0]
    m = Lasso(alpha=mu0 / (2 * dmat.shape[0]), fit_intercept=False, tol=1e-14, max_iter=200000)
    with warnings.catch_warnings():  # a duality gap of 1e-15 is "not converged" at tol 1e-14
        warnings.simplefilter("ignore")
        m.fit(dmat, phi)
    return m.coef_


def scores(problem, y, yhat):
    """S6-S9 of raw predictions (regression) or margins (classification)."""
    if problem == "regression":
        mse = float(np.mean((y - yhat) ** 2))
        var = float(np.var(y))
        return {"rmse": np.sqrt(mse), "explained_variance": 1 - mse / var if var > 0 else np.nan}
    pos, neg = yhat[y > 0.5], yhat[y <= 0.5]
    if len(pos) and len(neg):
        wins = np.sum(pos[:, None] > neg[None, :]) + 0.5 * np.sum(pos[:, None] == neg[None, :])
        auc = wins / (len(pos) * len(neg))
    else:
        auc = np.nan
    return {"auc": float(auc), "accuracy": float(np.mean((yhat > 0) == (y > 0.5)))}


def primary_metric(problem):
    return "explained_variance" if problem == "regression" else "auc"
