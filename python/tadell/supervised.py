"""Lifelong regression and classification in scikit-learn's conventions.

The supervised family of the CLI (docs/supervised.md) from Python: the base
learner (`base_fit`), the metrics, the descriptor transform and the CSV
loader of the CLI, and estimators over the module's learners:

- online (a lifelong stream of tasks): `EllaRegressor`, `EllaClassifier`,
  `TaDeLLRegressor`, `TaDeLLClassifier` with
  `partial_fit(X, y, task=..., descriptor=...)`;
- batch: `GoMtlRegressor`, `GoMtlClassifier`, `TaDeMtlRegressor`,
  `TaDeMtlClassifier` with `fit(Xs, ys, tasks=None, descriptors=None)`;
- one task: `SingleTaskRegressor`, `SingleTaskClassifier` (the base
  learner; also what `zero_shot(descriptor)` returns).

X holds the features without the constant column: the estimators append
it (so a model's last entry, `intercept_`, is its intercept), and append
`descriptor_constant` to the descriptor (the configs' descriptor.constant;
0 = none). The descriptor is otherwise used as given: the CLI standardises
descriptors over a trial's training tasks (`descriptor_features` computes
that), so pass standardised descriptors to get the CLI's models.

Not the policy-gradient `tadell.Ella` (= `tadell.PgElla`): these estimators
take data sets, and compute each task's alpha(t) and Gamma(t) themselves.
"""

import collections
import inspect

import numpy as np

from ._tadell import _supervised as _s

__all__ = [
    "base_fit", "predict", "evaluate", "rmse", "explained_variance", "auc", "accuracy",
    "learner_seed", "descriptor_features", "load_csv", "Dataset", "DataTask", "NotFittedError",
    "SingleTaskRegressor", "SingleTaskClassifier", "EllaRegressor", "EllaClassifier",
    "TaDeLLRegressor", "TaDeLLClassifier", "GoMtlRegressor", "GoMtlClassifier",
    "TaDeMtlRegressor", "TaDeMtlClassifier",
]

BaseFit = collections.namedtuple("BaseFit", "alpha gamma iterations")
DataTask = collections.namedtuple("DataTask", "name X y descriptor")
Dataset = collections.namedtuple(
    "Dataset", "problem tasks feature_names descriptor_names source source_hash")

predict, evaluate = _s.predict, _s.evaluate
rmse, explained_variance, auc, accuracy = _s.rmse, _s.explained_variance, _s.auc, _s.accuracy
learner_seed = _s.learner_seed


class NotFittedError(ValueError, AttributeError):
    """An estimator used before it was fitted (as scikit-learn's NotFittedError)."""


def base_fit(X, y, problem, **options):
    """alpha(t), Gamma(t) of the base learner on X (constant column last), y.

    problem is 'regression' (ridge, Eqs. S1-S2 of docs/supervised_method.md) or
    'classification' (L2-logistic, Eqs. S3-S5); options are the config's
    `base:` keys beta, c, tolerance, max_iterations with the CLI's defaults.
    """
    fit = _s.base_fit(X, y, problem, **options)
    return BaseFit(fit["alpha"], fit["gamma"], fit["iterations"])


def descriptor_features(train_descriptors, descriptors, **options):
    """phi(m) of each row of `descriptors` as the CLI computes it.

    The statistics come from the rows of train_descriptors (a trial's training
    tasks); options are the config's `descriptor:` keys transform
    ('standardize' or 'raw') and constant (appended; 0 = none).
    """
    return _s.descriptor_features(train_descriptors, descriptors, **options)


def load_csv(**options):
    """A data set from a CSV file: the keys of a config's data.csv section.

    Returns a Dataset whose tasks are DataTask(name, X, y, descriptor), X
    without the constant column, in the file's order of tasks; with
    standardize=True the features and descriptors are z-scored over all rows
    and tasks exactly as the CLI does (docs/supervised_data.md).
    """
    d = _s.load_csv(**options)
    tasks = [DataTask(t["name"], t["x"][:, :-1], t["y"], t["descriptor"]) for t in d["tasks"]]
    return Dataset(d["problem"], tasks, d["feature_names"], d["descriptor_names"], d["source"],
                   d["source_hash"])


def _array(name, value, ndim):
    """value as a float array of `ndim` dimensions (TypeError when not numbers)."""
    a = np.asarray(value)
    if np.iscomplexobj(a):
        raise TypeError(f"{name} must be real, got a complex array")
    try:
        a = a.astype(float)
    except (TypeError, ValueError) as e:
        raise TypeError(f"{name} must be an array of numbers ({e})") from None
    if a.ndim != ndim:
        raise ValueError(f"{name} must have {ndim} dimension{'s' if ndim > 1 else ''}, "
                         f"got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite (it holds NaN or inf)")
    return a


def _with_constant(X, n_features=None):
    X = _array("X", X, 2)
    if X.shape[0] == 0:
        raise ValueError("X must have at least one row")
    if n_features is not None and X.shape[1] != n_features:
        raise ValueError(f"X has {X.shape[1]} features, but the estimator was fitted with "
                         f"{n_features}")
    return np.hstack([X, np.ones((X.shape[0], 1))])


class _Estimator:
    """get_params / set_params over the constructor's arguments (scikit-learn's rule)."""

    _problem = None
    _base_keys = ("tol", "max_iter")  # the attributes of the logistic base learner's Newton

    @classmethod
    def _get_param_names(cls):
        sig = inspect.signature(cls.__init__)
        return sorted(p.name for p in sig.parameters.values()
                      if p.name != "self" and p.kind != p.VAR_KEYWORD)

    def get_params(self, deep=True):
        return {name: getattr(self, name) for name in self._get_param_names()}

    def set_params(self, **params):
        valid = self._get_param_names()
        for key, value in params.items():
            if key not in valid:
                raise ValueError(f"invalid parameter {key!r} for {type(self).__name__}; "
                                 f"valid parameters: {', '.join(valid)}")
            setattr(self, key, value)
        return self

    def __repr__(self):
        args = ", ".join(f"{k}={v!r}" for k, v in self.get_params().items())
        return f"{type(self).__name__}({args})"

    def _base_options(self):
        if self._problem == "regression":
            return {"beta": self.beta}
        tol, max_iter = self._base_keys
        return {"c": self.C, "tolerance": getattr(self, tol),
                "max_iterations": getattr(self, max_iter)}

    def _require_fitted(self, attribute):
        if not hasattr(self, attribute):
            raise NotFittedError(f"this {type(self).__name__} is not fitted yet; call "
                                 f"{'partial_fit' if hasattr(self, 'partial_fit') else 'fit'} "
                                 "first")


class _ModelMixin:
    """predict / predict_proba / score of one model theta = [coef_, intercept_]."""

    def _theta_predict(self, X, theta):
        return predict(_with_constant(X, len(theta) - 1), theta, self._problem)

    def _theta_score(self, X, y, theta):
        metric = "explained_variance" if self._problem == "regression" else "accuracy"
        return evaluate(_with_constant(X, len(theta) - 1), y, theta, self._problem)[metric]

    def _theta_label(self, X, theta):
        return (self._theta_predict(X, theta) >= 0.5).astype(int)

    def _theta_proba(self, X, theta):
        p = self._theta_predict(X, theta)
        return np.column_stack([1.0 - p, p])


class _SingleTask(_Estimator, _ModelMixin):
    def fit(self, X, y):
        """The base learner on (X, y): alpha = [coef_, intercept_], Gamma in gamma_."""
        fit = base_fit(_with_constant(X), y, self._problem, **self._base_options())
        self._set_theta(fit.alpha)
        self.gamma_ = fit.gamma
        self.n_iter_ = fit.iterations
        return self

    def _set_theta(self, theta, code=None):
        self.coef_, self.intercept_ = theta[:-1].copy(), float(theta[-1])
        self.n_features_in_ = len(theta) - 1
        if code is not None:
            self.code_ = code
        if self._problem == "classification":
            self.classes_ = np.array([0, 1])
        return self

    @property
    def theta_(self):
        self._require_fitted("coef_")
        return np.append(self.coef_, self.intercept_)

    def predict(self, X):
        """X coef_ + intercept_ (regression) or the label, 1 where P(y = 1) >= 0.5."""
        if self._problem == "regression":
            return self._theta_predict(X, self.theta_)
        return self._theta_label(X, self.theta_)

    def score(self, X, y):
        """1 - MSE / Var(y) (regression, as r2_score) or accuracy."""
        return self._theta_score(X, y, self.theta_)


class SingleTaskRegressor(_SingleTask):
    """Ridge regression with the CLI's base learner (Eqs. S1-S2); beta its weight."""

    _problem = "regression"

    def __init__(self, beta=1e-3):
        self.beta = beta


class SingleTaskClassifier(_SingleTask):
    """L2-logistic regression with the CLI's base learner (Eqs. S3-S5), scikit-learn's C."""

    _problem = "classification"

    def __init__(self, C=1.0, tol=1e-10, max_iter=100):
        self.C, self.tol, self.max_iter = C, tol, max_iter

    def predict_proba(self, X):
        """(n, 2): P(y = 0), P(y = 1)."""
        return self._theta_proba(X, self.theta_)

    def decision_function(self, X):
        """The margins X coef_ + intercept_ (the log-odds of y = 1)."""
        return predict(_with_constant(X, len(self.theta_) - 1), self.theta_, "regression")


from ._supervised_learners import (  # noqa: E402
    EllaRegressor, EllaClassifier, TaDeLLRegressor, TaDeLLClassifier, GoMtlRegressor,
    GoMtlClassifier, TaDeMtlRegressor, TaDeMtlClassifier)
