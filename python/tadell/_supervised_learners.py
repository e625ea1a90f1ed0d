"""The multi-task estimators of tadell.supervised (its docstring says the conventions).

Online (a lifelong stream): EllaRegressor/Classifier (PG-ELLA's update on
the supervised alpha(t), Gamma(t): ELLA) and TaDeLLRegressor/Classifier
(Alg. 1 and 2), with partial_fit per task presentation. Batch:
GoMtlRegressor/Classifier and TaDeMtlRegressor/Classifier, with fit on
lists of per-task arrays. Hyper-parameters are the CLI's option names and
defaults (docs/configuration.md): k, mu, lam (the config's lambda; not
`lambda_`, since a trailing underscore marks a fitted attribute),
init_scale, rho, rho_scale, zero_shot_mu, lasso (a dict of the LASSO's
tolerance and max_iterations), tol and max_iter of the batch alternation,
and the base learner's beta (regression) or C, base_tol, base_max_iter
(classification). random_state is the learner's stream root (a CLI trial's:
tadell.supervised.learner_seed).
"""

import numbers

import numpy as np

from . import GoMtl, PgElla, TaDeLL, TaDeMtl
from .supervised import (SingleTaskClassifier, SingleTaskRegressor, _array,
                         _Estimator, _ModelMixin, _with_constant, base_fit, predict)


def _store(self, args):
    for key, value in args.items():
        if key != "self":
            setattr(self, key, value)


class _MultiTask(_Estimator, _ModelMixin):
    _learner = None
    _uses_descriptors = False
    _base_keys = ("base_tol", "base_max_iter")
    _batch = False

    def _learner_options(self):
        o = {"k": self.k, "mu": self.mu, "lambda": self.lam, "init_scale": self.init_scale,
             "lasso": self.lasso}
        if self._uses_descriptors:
            o.update(rho=self.rho, rho_scale=self.rho_scale, zero_shot_mu=self.zero_shot_mu)
        if self._batch:
            o.update(tolerance=self.tol, max_iterations=self.max_iter)
        return o

    def _make_learner(self, dim, descriptor_dim):
        seed = self.random_state
        if not isinstance(seed, numbers.Integral) or isinstance(seed, bool) or \
                not 0 <= seed < 2 ** 64:
            raise ValueError(f"random_state must be a whole number in [0, 2^64), got {seed!r}")
        constant = 1 if self._uses_descriptors and self.descriptor_constant != 0 else 0
        return self._learner(dim, descriptor_dim, seed=int(seed),
                             constant_features=constant, **self._learner_options())

    def _phi(self, descriptor, name="descriptor", dm=None):
        """The descriptor with descriptor_constant appended; None for ELLA and GO-MTL."""
        if not self._uses_descriptors:
            return None
        if descriptor is None:
            raise ValueError(f"{type(self).__name__} needs the task's descriptor")
        m = _array(name, descriptor, 1)
        if dm is not None and len(m) != dm:
            raise ValueError(f"{name} has {len(m)} entries, but the estimator was fitted with "
                             f"{dm}")
        c = self.descriptor_constant
        if not isinstance(c, numbers.Real) or isinstance(c, bool) or not np.isfinite(c):
            raise ValueError(f"descriptor_constant must be a finite number, got {c!r}")
        return np.append(m, float(c)) if c != 0 else m

    def _fit_task(self, X, y, n_features=None):
        return base_fit(_with_constant(X, n_features), y, self._problem, **self._base_options())

    def _task_lists(self, Xs, ys, tasks, descriptors):
        """fit's arguments, checked: lists of T arrays, T distinct labels, (T, dm)."""
        if isinstance(Xs, np.ndarray) and Xs.ndim == 2:
            raise ValueError("Xs must be a list of per-task feature arrays, got one 2-D array")
        Xs, ys = list(Xs), list(ys)
        if not Xs or len(ys) != len(Xs):
            raise ValueError(f"Xs and ys must be non-empty lists of equal length, got {len(Xs)} "
                             f"and {len(ys)}")
        tasks = list(range(len(Xs))) if tasks is None else list(tasks)
        try:
            distinct = len(set(tasks)) == len(tasks)
        except TypeError:
            raise TypeError("tasks must be hashable labels") from None
        if len(tasks) != len(Xs) or not distinct:
            raise ValueError(f"tasks must be {len(Xs)} distinct labels, got {tasks!r}")
        if not self._uses_descriptors:
            return Xs, ys, tasks, None
        if descriptors is None:
            raise ValueError(f"{type(self).__name__} needs descriptors, one per task")
        descriptors = _array("descriptors", descriptors, 2)
        if len(descriptors) != len(Xs):
            raise ValueError(f"descriptors must have {len(Xs)} rows, got {len(descriptors)}")
        return Xs, ys, tasks, descriptors

    def _id(self, task):
        self._require_fitted("learner_")
        try:
            return self._ids[task]
        except (KeyError, TypeError):
            raise KeyError(f"task {task!r} was never given to this {type(self).__name__}") \
                from None

    def _theta(self, task):
        task_id = self._id(task)
        return self.learner_.theta(task_id)

    @property
    def tasks_(self):
        """The task labels, in the learner's task order."""
        self._require_fitted("learner_")
        return sorted(self._ids, key=self._ids.get)

    def _stack(self, per_task):
        return np.array([per_task(self._ids[t]) for t in self.tasks_])

    @property
    def coef_(self):
        """(T, d): each task's model L s(t) without its intercept, in tasks_ order."""
        return self._stack(self.learner_.theta)[:, :-1] if self._fitted() else None

    @property
    def intercept_(self):
        """(T,): each task's intercept, the last entry of L s(t)."""
        return self._stack(self.learner_.theta)[:, -1] if self._fitted() else None

    @property
    def codes_(self):
        """(T, k): the tasks' codes s(t), in tasks_ order."""
        codes = self.learner_.codes if self._fitted() else None
        return self._stack(lambda i: codes[i])

    @property
    def alphas_(self):
        """(T, d + 1): the tasks' single-task models alpha(t), in tasks_ order."""
        return self._stack(lambda i: self._alphas[i]) if self._fitted() else None

    @property
    def L_(self):
        """(d + 1, k): the shared basis; its last row gives the intercepts."""
        return self.learner_.L if self._fitted() else None

    def _fitted(self):
        """True, or NotFittedError."""
        self._require_fitted("learner_")
        return True

    def predict(self, X, task):
        """Task `task`'s model on X: X coef + intercept, or (classifiers) the labels."""
        if self._problem == "regression":
            return self._theta_predict(X, self._theta(task))
        return self._theta_label(X, self._theta(task))

    def score(self, X, y, task):
        """1 - MSE / Var(y) (regression: scikit-learn's r2_score) or accuracy."""
        return self._theta_score(X, y, self._theta(task))

    def _zero_shot_model(self, descriptor):
        self._require_fitted("learner_")
        phi = self._phi(descriptor, dm=self.n_descriptor_features_in_)
        theta, code = self.learner_.zero_shot(phi, return_code=True)
        if self._problem == "regression":
            return SingleTaskRegressor(beta=self.beta)._set_theta(theta, code)
        return SingleTaskClassifier(C=self.C, tol=self.base_tol,
                                    max_iter=self.base_max_iter)._set_theta(theta, code)


class _ClassifierMixin:
    def predict_proba(self, X, task):
        """(n, 2): P(y = 0), P(y = 1) under task `task`'s model."""
        return self._theta_proba(X, self._theta(task))

    def decision_function(self, X, task):
        """The margins under task `task`'s model (the log-odds of y = 1)."""
        theta = self._theta(task)
        return predict(_with_constant(X, len(theta) - 1), theta, "regression")

    @property
    def classes_(self):
        self._require_fitted("learner_")
        return np.array([0, 1])


class _DescriptorMixin:
    @property
    def D_(self):
        """(dm + 1, k): the descriptor basis (its last row for descriptor_constant)."""
        self._require_fitted("learner_")
        return self.learner_.D

    @property
    def zero_shot_mu_(self):
        self._require_fitted("learner_")
        return self.learner_.zero_shot_mu

    def zero_shot(self, descriptor):
        """A fitted SingleTask model for a task known only by its descriptor (Alg. 2).

        Its coef_, intercept_ are L s~, code_ is s~; it has predict, score (and
        predict_proba for classifiers)."""
        return self._zero_shot_model(descriptor)


class _Online(_MultiTask):
    def fit(self, Xs, ys, tasks=None, descriptors=None):
        """A fresh learner, then one partial_fit per task in the lists' order (one pass)."""
        Xs, ys, tasks, descriptors = self._task_lists(Xs, ys, tasks, descriptors)
        for attribute in ("learner_", "_ids", "_alphas", "n_features_in_",
                          "n_descriptor_features_in_"):
            self.__dict__.pop(attribute, None)
        for i, (X, y) in enumerate(zip(Xs, ys)):
            self.partial_fit(X, y, tasks[i], None if descriptors is None else descriptors[i])
        return self

    def partial_fit(self, X, y, task, descriptor=None):
        """One presentation of task `task` (Alg. 1): alpha(t), Gamma(t) of (X, y).

        A task given again replaces its earlier contribution with this (X, y).
        A whole-number task label (>= 0) is the learner's task number, so a
        stream numbered as the CLI numbers its tasks gives the CLI's models;
        other labels are numbered in the order first seen (one kind per
        estimator). ELLA ignores the descriptor."""
        n_features = getattr(self, "n_features_in_", None)
        dm = getattr(self, "n_descriptor_features_in_", None)
        phi = self._phi(descriptor, dm=dm)
        task_id = self._new_id(task)
        fit = self._fit_task(X, y, n_features)
        learner = getattr(self, "learner_", None)
        if learner is None:
            learner = self._make_learner(len(fit.alpha), 0 if phi is None else len(phi))
        learner.update(task_id, fit.alpha, fit.gamma, phi)
        if not hasattr(self, "learner_"):
            self.learner_, self._ids, self._alphas = learner, {}, {}
            self.n_features_in_ = len(fit.alpha) - 1
            if phi is not None:
                self.n_descriptor_features_in_ = len(np.asarray(descriptor, dtype=float))
        self._ids[task] = task_id
        self._alphas[task_id] = fit.alpha
        return self

    def _new_id(self, task):
        ids = getattr(self, "_ids", {})
        try:
            if task in ids:
                return ids[task]
        except TypeError:
            raise TypeError(f"task must be hashable, got {type(task).__name__}") from None
        whole = isinstance(task, numbers.Integral) and not isinstance(task, bool)
        if ids and whole != self._whole_labels:
            raise ValueError("task: whole-number labels and other labels cannot be mixed in "
                             f"one estimator (got {task!r} after {next(iter(ids))!r})")
        self._whole_labels = whole
        if not whole:
            return len(ids)
        if not 0 <= task < 2 ** 30:
            raise ValueError(f"task must be in [0, 2^30) when it is a whole number, got {task}")
        return int(task)


class _Batch(_MultiTask):
    _batch = True

    def fit(self, Xs, ys, tasks=None, descriptors=None):
        """All tasks at once: Xs, ys lists of per-task arrays; tasks their labels
        (default 0..T-1, the learner's task order); descriptors (T, dm)."""
        Xs, ys, tasks, descriptors = self._task_lists(Xs, ys, tasks, descriptors)
        phis = None if descriptors is None else np.array([self._phi(m) for m in descriptors])
        fits = []
        for i, (X, y) in enumerate(zip(Xs, ys)):
            try:
                fits.append(self._fit_task(X, y, len(fits[0].alpha) - 1 if fits else None))
            except ValueError as e:
                raise ValueError(f"task {tasks[i]!r}: {e}") from None
        learner = self._make_learner(len(fits[0].alpha), 0 if phis is None else phis.shape[1])
        learner.fit(np.array([f.alpha for f in fits]), np.array([f.gamma for f in fits]), phis)
        self.learner_ = learner
        self._ids = {t: i for i, t in enumerate(tasks)}
        self._alphas = {i: f.alpha for i, f in enumerate(fits)}
        self.n_features_in_ = len(fits[0].alpha) - 1
        if phis is not None:
            self.n_descriptor_features_in_ = descriptors.shape[1]
        return self

    @property
    def objective_(self):
        """J after each alternation."""
        self._require_fitted("learner_")
        return self.learner_.objective


# The estimators: constructors hold the hyper-parameters only (scikit-learn's rule).

class EllaRegressor(_Online):
    """ELLA (Ruvolo & Eaton 2013) on regression tasks: PG-ELLA's online basis update."""
    _learner, _problem = PgElla, "regression"

    def __init__(self, k=4, mu=1.0, lam=1e-3, init_scale=1.0, beta=1e-3, lasso=None,
                 random_state=0):
        _store(self, locals())


class EllaClassifier(_ClassifierMixin, _Online):
    """ELLA on binary classification tasks (L2-logistic base learner)."""
    _learner, _problem = PgElla, "classification"

    def __init__(self, k=4, mu=1.0, lam=1e-3, init_scale=1.0, C=1.0, base_tol=1e-10,
                 base_max_iter=100, lasso=None, random_state=0):
        _store(self, locals())


class TaDeLLRegressor(_DescriptorMixin, _Online):
    """TaDeLL (Alg. 1 and 2) on regression tasks, zero-shot models from descriptors."""
    _learner, _problem, _uses_descriptors = TaDeLL, "regression", True

    def __init__(self, k=4, mu=1.0, lam=1e-3, init_scale=1.0, rho="auto", rho_scale=1.0,
                 zero_shot_mu="auto", beta=1e-3, descriptor_constant=1.0, lasso=None,
                 random_state=0):
        _store(self, locals())


class TaDeLLClassifier(_DescriptorMixin, _ClassifierMixin, _Online):
    """TaDeLL on binary classification tasks, zero-shot models from descriptors."""
    _learner, _problem, _uses_descriptors = TaDeLL, "classification", True

    def __init__(self, k=4, mu=1.0, lam=1e-3, init_scale=1.0, rho="auto", rho_scale=1.0,
                 zero_shot_mu="auto", C=1.0, base_tol=1e-10, base_max_iter=100,
                 descriptor_constant=1.0, lasso=None, random_state=0):
        _store(self, locals())


class GoMtlRegressor(_Batch):
    """GO-MTL (Kumar & Daume 2012), the batch shared basis, on regression tasks."""
    _learner, _problem = GoMtl, "regression"

    def __init__(self, k=4, mu=1.0, lam=1e-3, init_scale=1.0, tol=1e-8, max_iter=100,
                 beta=1e-3, lasso=None, random_state=0):
        _store(self, locals())


class GoMtlClassifier(_ClassifierMixin, _Batch):
    """GO-MTL on binary classification tasks."""
    _learner, _problem = GoMtl, "classification"

    def __init__(self, k=4, mu=1.0, lam=1e-3, init_scale=1.0, tol=1e-8, max_iter=100, C=1.0,
                 base_tol=1e-10, base_max_iter=100, lasso=None, random_state=0):
        _store(self, locals())


class TaDeMtlRegressor(_DescriptorMixin, _Batch):
    """TaDeMTL, the batch coupled bases, on regression tasks, with zero-shot models."""
    _learner, _problem, _uses_descriptors = TaDeMtl, "regression", True

    def __init__(self, k=4, mu=1.0, lam=1e-3, init_scale=1.0, rho="auto", rho_scale=1.0,
                 zero_shot_mu="auto", tol=1e-8, max_iter=100, beta=1e-3,
                 descriptor_constant=1.0, lasso=None, random_state=0):
        _store(self, locals())


class TaDeMtlClassifier(_DescriptorMixin, _ClassifierMixin, _Batch):
    """TaDeMTL on binary classification tasks, with zero-shot models."""
    _learner, _problem, _uses_descriptors = TaDeMtl, "classification", True

    def __init__(self, k=4, mu=1.0, lam=1e-3, init_scale=1.0, rho="auto", rho_scale=1.0,
                 zero_shot_mu="auto", tol=1e-8, max_iter=100, C=1.0, base_tol=1e-10,
                 base_max_iter=100, descriptor_constant=1.0, lasso=None, random_state=0):
        _store(self, locals())


__all__ = ["EllaRegressor", "EllaClassifier", "TaDeLLRegressor", "TaDeLLClassifier",
           "GoMtlRegressor", "GoMtlClassifier", "TaDeMtlRegressor", "TaDeMtlClassifier"]
