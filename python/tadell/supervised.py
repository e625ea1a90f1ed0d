"""Lifelong regression and classification as scikit-learn estimators.

The supervised family of the CLI (docs/supervised.md) from Python: the base
learner (`base_fit`), the preprocessing (`fit_preprocess`,
`apply_preprocess`, `raw_model`), the metrics, the descriptor transform and
the CSV loader of the CLI, and scikit-learn estimators over the module's
learners (docs/python.md says how to use them):

- online (a lifelong stream of tasks): `EllaRegressor`, `EllaClassifier`,
  `TaDeLLRegressor`, `TaDeLLClassifier`;
- batch: `GoMtlRegressor`, `GoMtlClassifier`, `TaDeMtlRegressor`,
  `TaDeMtlClassifier`;
- one task: `SingleTaskRegressor`, `SingleTaskClassifier` (the base
  learner; also what `zero_shot(descriptor)` returns).

Each estimator follows the CLI's protocol (docs/supervised_method.md,
section 0): the feature standardisation and the target centring are fitted
at fit on the training rows and kept in `preprocess_`; the base learner fits
the transformed rows with an unpenalised intercept (`penalize_intercept`);
`coef_` and `intercept_` are the models of the raw data (Eq. P4), so
`predict` takes raw rows. X holds the features without the constant column.

Not the policy-gradient `tadell.Ella` (= `tadell.PgElla`): these estimators
take data sets, and compute each task's alpha(t) and Gamma(t) themselves.
"""

import collections

import numpy as np
from sklearn.base import BaseEstimator, ClassifierMixin, RegressorMixin
from sklearn.exceptions import NotFittedError
from sklearn.utils.multiclass import check_classification_targets
from sklearn.utils.validation import check_is_fitted

from . import _validate as v
from ._tadell import _supervised as _s

__all__ = [
    "base_fit", "predict", "evaluate", "rmse", "explained_variance", "auc", "accuracy",
    "learner_seed", "descriptor_features", "load_csv", "fit_preprocess", "apply_preprocess",
    "raw_model", "constant_model", "dataset_frame", "from_public_ella", "Dataset", "DataTask", "NotFittedError",
    "SingleTaskRegressor", "SingleTaskClassifier", "EllaRegressor", "EllaClassifier",
    "TaDeLLRegressor", "TaDeLLClassifier", "GoMtlRegressor", "GoMtlClassifier",
    "TaDeMtlRegressor", "TaDeMtlClassifier",
]

BaseFit = collections.namedtuple("BaseFit", "alpha gamma iterations")
DataTask = collections.namedtuple("DataTask", "name X y descriptor")
Dataset = collections.namedtuple(
    "Dataset", "problem tasks feature_names descriptor_names source source_hash")



def predict(X, theta, problem):
    """X theta (regression) or sigmoid(X theta) (classification); X with the constant last."""
    return _s.predict(X, theta, problem)


def evaluate(X, y, theta, problem):
    """Every metric of the problem for the model theta on (X, y), as the CLI scores a model
    (regression: rmse, explained_variance; classification, labels 0/1: auc, accuracy)."""
    return _s.evaluate(X, y, theta, problem)


def rmse(y_true, y_pred):
    """The root mean squared error (Eq. S6)."""
    return _s.rmse(y_true, y_pred)


def explained_variance(y_true, y_pred):
    """1 - MSE / Var(y) (Eq. S7; scikit-learn's r2_score up to rounding)."""
    return _s.explained_variance(y_true, y_pred)


def auc(y_true, y_score):
    """The area under the ROC curve of scores (margins or probabilities), ties counted half."""
    return _s.auc(y_true, y_score)


def accuracy(y_true, margins):
    """The share of labels (0/1) equal to [margin > 0]; a margin of exactly 0 predicts 0."""
    return _s.accuracy(y_true, margins)


def learner_seed(seed, trial, method, train_tasks, n=None):
    """The stream root of a method's learner in a supervised CLI trial (train_tasks the
    trial's training tasks; n the samples per task of a sample_efficiency fit)."""
    return _s.learner_seed(seed, trial, method, train_tasks, n)


def apply_preprocess(preprocess, X, y=None):
    """Eqs. P1-P2: (X~, y~) of (X, y), X with the constant column last (y~ None for y None)."""
    return _s.apply_preprocess(preprocess, X, y)


def raw_model(preprocess, theta):
    """Eq. P4: the model of the raw data equal to theta of the preprocessed data."""
    return _s.raw_model(preprocess, theta)


def constant_model(Xs, ys, problem):
    """Eq. S14: (0, ..., 0, b) with b the rows' mean target (regression) or the log-odds of
    label 1 (classification); Xs with the constant column last."""
    return _s.constant_model(list(Xs), list(ys), problem)


def base_fit(X, y, problem, **options):
    """alpha(t), Gamma(t) of the base learner on X (constant column last), y.

    problem is 'regression' (ridge, Eqs. S1-S2 of docs/supervised_method.md) or
    'classification' (L2-logistic, Eqs. S3-S5, labels 0/1); options are the
    config's `base:` keys beta, c, tolerance, max_iterations,
    penalize_intercept with the CLI's defaults.
    """
    fit = _s.base_fit(X, y, problem, **options)
    return BaseFit(fit["alpha"], fit["gamma"], fit["iterations"])


def fit_preprocess(Xs, ys, problem, **options):
    """Eqs. P1-P3: the statistics of the rows of the tasks' (X, y), X with the
    constant column last; options the config's `preprocess:` keys features
    ('standardize' or 'none') and target ('center', 'standardize', 'none').
    A dict: feature_mean, feature_scale, target_mean, target_scale,
    coupling_scale (what apply_preprocess and raw_model take)."""
    return _s.fit_preprocess(list(Xs), list(ys), problem, **options)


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
    without the constant column, in the file's order of tasks.
    """
    d = _s.load_csv(**options)
    tasks = [DataTask(t["name"], t["x"][:, :-1], t["y"], t["descriptor"]) for t in d["tasks"]]
    return Dataset(d["problem"], tasks, d["feature_names"], d["descriptor_names"], d["source"],
                   d["source_hash"])


def dataset_frame(dataset, task_column="task"):
    """(X, y) of a Dataset in the estimators' multi-task layout: X a DataFrame with the
    column `task_column` (each row's task name), the descriptor columns (named by
    dataset.descriptor_names) and the feature columns; y a Series. Pass
    task_column=... and descriptor_columns=dataset.descriptor_names to the estimator."""
    import pandas as pd
    frames, ys = [], []
    for t in dataset.tasks:
        f = pd.DataFrame(t.X, columns=list(dataset.feature_names))
        for j, name in reversed(list(enumerate(dataset.descriptor_names))):
            f.insert(0, name, float(t.descriptor[j]))
        f.insert(0, task_column, t.name)
        frames.append(f)
        ys.append(t.y)
    y = pd.Series(np.concatenate(ys), name="y")
    return pd.concat(frames, ignore_index=True), y


def from_public_ella(mu, lam, n, d, problem):
    """Our (mu, lam) for the public ELLA code's ELLA(d, k, base_learner, mu, lam)
    (docs/supervised_method.md, section 4; docs/python.md has the table).

    d is that code's d, the length of its theta (the columns of its X, a bias
    column of its own included: 10 in its landmine example, as our 9 features
    plus the constant one); n a task's training samples. Its task codes are
    scikit-learn's Lasso(alpha=mu / (2 n)) on a design of d rows, and its D(t)
    is Gamma(t) / c (c = 2 for linear regression, 1 for logistic regression),
    so our objective has the same minimisers at mu = c d mu_E / n and
    lam = c lam_E (exact only when every task has the same n). Returns
    {"mu": ..., "lam": ...}, the keyword arguments of EllaRegressor/Classifier.
    """
    c = {"regression": 2.0, "classification": 1.0}.get(problem)
    if c is None:
        raise ValueError(f"problem must be 'regression' or 'classification', got {problem!r}")
    mu, lam = v.real("mu", mu, 0.0), v.real("lam", lam, 0.0)
    n, d = v.real("n", n, positive=True), v.whole("d", d, 1)
    return {"mu": c * d * mu / n, "lam": c * lam}


class _Base(BaseEstimator):
    """The options shared by every estimator: the base learner's and the preprocessing's."""

    _problem = None
    _base_keys = ("tol", "max_iter")  # the logistic base learner's Newton, by attribute

    def _base_options(self):
        o = {"penalize_intercept": v.flag("penalize_intercept", self.penalize_intercept)}
        if self._problem == "regression":
            o["beta"] = v.real("beta", self.beta, positive=True)
            return o
        tol, max_iter = self._base_keys
        o.update(c=v.real("C", self.C, positive=True),
                 tolerance=v.real(tol, getattr(self, tol), positive=True),
                 max_iterations=v.whole(max_iter, getattr(self, max_iter), 1))
        return o

    def _preprocess_options(self):
        o = {"features": v.choice("preprocess_features", self.preprocess_features,
                                  ("standardize", "none"))}
        if self._problem == "regression":
            o["target"] = v.choice("preprocess_target", self.preprocess_target,
                                   ("center", "standardize", "none"))
        return o

    # Classifiers: any two labels, classes_ sorted (np.unique), 0/1 inside.
    def _learn_classes(self, ys, classes=None):
        if self._problem == "regression":
            return
        if classes is None:
            labels = np.concatenate([np.asarray(y) for y in ys])
            check_classification_targets(labels)
            classes = np.unique(labels)
        else:
            classes = np.unique(np.asarray(classes))
            check_classification_targets(classes)
        if len(classes) != 2:
            raise ValueError(f"y: {type(self).__name__} is a binary classifier; it needs "
                             f"exactly 2 classes, got {len(classes)} class(es)")
        self.classes_ = classes

    def _encode(self, y):
        """y as floats (regression) or 0.0/1.0 by classes_ (unknown labels refused)."""
        if self._problem == "regression":
            return np.asarray(y, dtype=np.float64)
        y = np.asarray(y)
        index = np.searchsorted(self.classes_, y)
        index = np.clip(index, 0, 1)
        if not np.all(self.classes_[index] == y):
            raise ValueError(f"y holds labels outside classes_ {list(self.classes_)}")
        return index.astype(np.float64)

    def _labels(self, margins):
        """Label classes_[1] where the margin is > 0; a margin of exactly 0 gives classes_[0]."""
        return self.classes_[(np.asarray(margins) > 0).astype(int)]

    def _more_tags(self):
        return {"binary_only": self._problem == "classification"}


def _margins(Xc, theta):
    """X theta as the CLI computes a model's margins (constant column last in Xc)."""
    return _s.predict(Xc, theta, "regression")


def _proba(margins):
    p1 = 1.0 / (1.0 + np.exp(-margins))
    return np.column_stack([1.0 - p1, p1])


def _log_proba(margins):
    return np.column_stack([-np.logaddexp(0.0, margins), -np.logaddexp(0.0, -margins)])


class _SingleTask(_Base):
    def fit(self, X, y):
        """The base learner on the preprocessed (X, y); coef_, intercept_ of the raw data."""
        regression = self._problem == "regression"
        X, y = self._validate_data(X, y, dtype=np.float64, y_numeric=regression)
        base, pre_options = self._base_options(), self._preprocess_options()
        self._learn_classes([y])
        y = self._encode(y)
        Xc = v.with_constant(X)
        pre = fit_preprocess([Xc], [y], self._problem, **pre_options)
        Xt, yt = apply_preprocess(pre, Xc, y)
        fit = base_fit(Xt, yt, self._problem, **base)
        self.preprocess_ = pre
        self.alpha_, self.gamma_ = fit.alpha, fit.gamma
        self.n_iter_ = max(1, fit.iterations)
        return self._set_theta(raw_model(pre, fit.alpha))

    def _set_theta(self, theta, code=None):
        self.coef_, self.intercept_ = np.array(theta[:-1]), float(theta[-1])
        if code is not None:
            self.code_ = code
        return self

    @property
    def theta_(self):
        """[coef_, intercept_]: the model of the raw data."""
        check_is_fitted(self, "coef_")
        return np.append(self.coef_, self.intercept_)

    def _rows(self, X):
        check_is_fitted(self, "coef_")
        if hasattr(self, "n_features_in_"):
            X = self._validate_data(X, dtype=np.float64, reset=False)
        else:  # a zero-shot model: never fitted to data of its own
            X = v.features(X, n_features=len(self.coef_))
        return v.with_constant(X)

    def _margins_of(self, X):
        return _margins(self._rows(X), self.theta_)


class SingleTaskRegressor(RegressorMixin, _SingleTask):
    """Ridge regression: the CLI's base learner (Eqs. S1-S2) and preprocessing (P1-P4).

    beta is the ridge weight on the mean squared error; preprocess_features
    ('standardize' or 'none') and preprocess_target ('center',
    'standardize', 'none') the config's preprocess: keys; penalize_intercept
    the base: key (False: the intercept is not shrunk)."""

    _problem = "regression"

    def __init__(self, beta=1e-3, preprocess_features="standardize", preprocess_target="center",
                 penalize_intercept=False):
        self.beta = beta
        self.preprocess_features = preprocess_features
        self.preprocess_target = preprocess_target
        self.penalize_intercept = penalize_intercept

    def predict(self, X):
        """X coef_ + intercept_."""
        return self._margins_of(X)


class SingleTaskClassifier(ClassifierMixin, _SingleTask):
    """L2-logistic regression: the CLI's base learner (Eqs. S3-S5), scikit-learn's C.

    Any two labels (classes_, sorted); tol and max_iter are its Newton's
    method's; preprocess_features and penalize_intercept as in
    SingleTaskRegressor."""

    _problem = "classification"

    def __init__(self, C=1.0, tol=1e-10, max_iter=100, preprocess_features="standardize",
                 penalize_intercept=False):
        self.C, self.tol, self.max_iter = C, tol, max_iter
        self.preprocess_features = preprocess_features
        self.penalize_intercept = penalize_intercept

    def decision_function(self, X):
        """The margins X coef_ + intercept_ (the log-odds of classes_[1])."""
        return self._margins_of(X)

    def predict(self, X):
        """classes_[1] where the margin is > 0, else classes_[0] (also at exactly 0)."""
        return self._labels(self.decision_function(X))

    def predict_proba(self, X):
        """(n, 2): P(classes_[0]), P(classes_[1])."""
        return _proba(self.decision_function(X))

    def predict_log_proba(self, X):
        """(n, 2): the logarithms of predict_proba, without its rounding to 0."""
        return _log_proba(self.decision_function(X))


def _zero_shot_model(est, theta, code):
    """A fitted single-task model theta (raw data) for a task known by its descriptor."""
    if est._problem == "regression":
        m = SingleTaskRegressor(beta=est.beta, preprocess_features=est.preprocess_features,
                                preprocess_target=est.preprocess_target,
                                penalize_intercept=est.penalize_intercept)
    else:
        m = SingleTaskClassifier(C=est.C, tol=est.base_tol, max_iter=est.base_max_iter,
                                 preprocess_features=est.preprocess_features,
                                 penalize_intercept=est.penalize_intercept)
        m.classes_ = est.classes_
    m.preprocess_ = est.preprocess_
    return m._set_theta(theta, code)


from ._supervised_estimators import (  # noqa: E402
    EllaRegressor, EllaClassifier, TaDeLLRegressor, TaDeLLClassifier, GoMtlRegressor,
    GoMtlClassifier, TaDeMtlRegressor, TaDeMtlClassifier)
