"""The multi-task estimators of tadell.supervised (its docstring and docs/python.md).

Online (a lifelong stream): EllaRegressor/Classifier (PG-ELLA's update on
the supervised alpha(t), Gamma(t): ELLA) and TaDeLLRegressor/Classifier
(Alg. 1 and 2). Batch: GoMtlRegressor/Classifier and
TaDeMtlRegressor/Classifier. Each takes the multi-task layout (_layout.py:
fit(X, y), predict(X), score(X, y)) or lists of per-task arrays. The
hyper-parameters are the CLI's option names and defaults
(docs/configuration.md); `lam` is the config's lambda.
"""

import numpy as np
from sklearn.utils.validation import check_is_fitted

from . import _layout
from . import _validate as v
from .supervised import (_Base, _log_proba, _margins, _proba, _zero_shot_model, apply_preprocess,
                         base_fit, descriptor_features, evaluate, fit_preprocess, raw_model)

# The checks of scikit-learn's suite (sklearn.utils.estimator_checks) that a
# multi-task estimator cannot pass, with the reason: the one place they are
# listed (the `_xfail_checks` tag; tests/python_module/test_sklearn_checks.py
# runs each and requires it to fail, so the list cannot go stale).
_NO_ZERO_SHOT = (
    "it predicts a held-out part of the check's X, whose rows are tasks never given, and "
    "{name} has no zero-shot model (a ValueError naming task_column)")
_DICT_LABEL = (
    "the check's dict lands in the task column: an unhashable task label is refused with a "
    "ValueError naming task_column, not the TypeError of a float conversion")
_OWN_LABEL = (
    "nearly every row of the check's X is a task of its own (one label each), and {name}'s "
    "shared-basis models of those tasks predict one label throughout")
XFAIL_CHECKS = {
    "EllaRegressor": {"check_fit_idempotent": _NO_ZERO_SHOT, "check_dtype_object": _DICT_LABEL},
    "GoMtlRegressor": {"check_fit_idempotent": _NO_ZERO_SHOT, "check_dtype_object": _DICT_LABEL},
    "EllaClassifier": {"check_fit_idempotent": _NO_ZERO_SHOT, "check_dtype_object": _DICT_LABEL,
                       "check_decision_proba_consistency": _NO_ZERO_SHOT,
                       "check_classifiers_classes": _OWN_LABEL},
    "GoMtlClassifier": {"check_fit_idempotent": _NO_ZERO_SHOT, "check_dtype_object": _DICT_LABEL,
                        "check_decision_proba_consistency": _NO_ZERO_SHOT,
                        "check_classifiers_classes": _OWN_LABEL},
    "TaDeLLClassifier": {"check_classifiers_classes": _OWN_LABEL},
}


class _MultiTask(_Base):
    _learner = None
    _uses_descriptors = False
    _base_keys = ("base_tol", "base_max_iter")
    _batch = False

    def _more_tags(self):
        name = type(self).__name__
        checks = {check: why.format(name=name)
                  for check, why in XFAIL_CHECKS.get(name, {}).items()}
        # poor_score: in the checks' data nearly every row is a task of its own, so the
        # training score says nothing about the estimator.
        return {"binary_only": self._problem == "classification", "poor_score": True,
                "_xfail_checks": checks}

    # ---- the options, checked at fit
    def _learner_options(self):
        o = {"k": v.whole("k", self.k, 1), "mu": v.real("mu", self.mu, 0.0),
             "lambda": v.real("lam", self.lam, 0.0),
             "init_scale": v.real("init_scale", self.init_scale, 0.0),
             "lasso": v.lasso(self.lasso)}
        if self._uses_descriptors:
            o.update(rho=v.auto_or_real("rho", self.rho),
                     rho_scale=v.real("rho_scale", self.rho_scale, positive=True),
                     zero_shot_mu=v.auto_or_real("zero_shot_mu", self.zero_shot_mu))
        if self._batch:
            o.update(tolerance=v.real("tol", self.tol, positive=True),
                     max_iterations=v.whole("max_iter", self.max_iter, 1))
        return o

    def _descriptor_options(self):
        if not self._uses_descriptors:
            return None
        return {"transform": v.choice("descriptor_transform", self.descriptor_transform,
                                      ("standardize", "raw")),
                "constant": v.real("descriptor_constant", self.descriptor_constant)}

    def _check_options(self):
        return (self._learner_options(), self._base_options(), self._preprocess_options(),
                self._descriptor_options(), v.seed(self.random_state))

    # ---- inputs: the layout or lists of tasks
    def _tasks_of(self, X, y, tasks, descriptors, reset):
        """[(label, X (n, d), y, descriptor)] of either input form."""
        if _layout.is_task_list(X):
            self._layout = False
            Xs, ys = list(X), list(y) if y is not None else None
            if ys is None or len(ys) != len(Xs):
                raise ValueError(f"y must be a list of {len(Xs)} per-task targets")
            tasks = list(range(len(Xs))) if tasks is None else list(tasks)
            if len(tasks) != len(Xs):
                raise ValueError(f"tasks must hold {len(Xs)} labels, got {len(tasks)}")
            tasks = [v.task_label(t, "tasks") for t in tasks]
            if len(set(tasks)) != len(tasks):
                raise ValueError(f"tasks must be distinct labels, got {tasks!r}")
            if self._uses_descriptors:
                if descriptors is None:
                    raise ValueError(f"descriptors: {type(self).__name__} needs one per task")
                descriptors = v.features(descriptors, "descriptors")
                if len(descriptors) != len(Xs):
                    raise ValueError(f"descriptors must have {len(Xs)} rows, got "
                                     f"{len(descriptors)}")
            d = None if reset else self._d
            out = []
            for i, (Xt, yt) in enumerate(zip(Xs, ys)):
                Xt = v.features(Xt, f"X[{i}]", d)
                d = Xt.shape[1]
                m = descriptors[i] if self._uses_descriptors else None
                out.append((tasks[i], Xt, v.target(yt, len(Xt), self._problem == "regression",
                                                   f"y[{i}]"), m))
            if reset:
                self.n_features_in_ = d
            return out
        if tasks is not None or descriptors is not None:
            raise ValueError("tasks and descriptors are for the list-of-tasks form; the 2-D X "
                             "holds them in task_column and descriptor_columns")
        self._layout = True
        labels, D, F = _layout.split(self, X, reset)
        if not reset and F.shape[1] != self._d:
            raise ValueError(f"X has {F.shape[1]} feature columns, but the estimator is "
                             f"expecting {self._d}")
        y = v.target(y, len(F), self._problem == "regression")
        return [(t, F[rows], y[rows], m) for t, rows, m in _layout.groups(labels, D)]

    # ---- fitting
    def _start(self, tasks, classes=None):
        """Options checked; classes_, the preprocessing and descriptor statistics of `tasks`."""
        self._options = self._check_options()
        self._params = repr(sorted(self.get_params(deep=False).items()))
        self._learn_classes([y for _, _, y, _ in tasks], classes)
        parts = [v.with_constant(X) for _, X, _, _ in tasks]
        self.preprocess_ = fit_preprocess(parts, [self._encode(y) for _, _, y, _ in tasks],
                                          self._problem, **self._options[2])
        self._d = parts[0].shape[1] - 1
        if self._uses_descriptors:
            self.descriptors_train_ = np.array([m for _, _, _, m in tasks])
            self.n_descriptor_features_in_ = self.descriptors_train_.shape[1]
        self._ids, self._alphas = {}, {}

    def _phi(self, m):
        if not self._uses_descriptors:
            return None
        m = v.features(np.atleast_2d(m), "descriptor", self.n_descriptor_features_in_)
        return descriptor_features(self.descriptors_train_, m, **self._options[3])[0]

    def _fit_task(self, label, X, y):
        """alpha~(t) / c, Gamma(t) of one task's raw rows (Eqs. P1-P3, S1-S5)."""
        Xt, yt = apply_preprocess(self.preprocess_, v.with_constant(X), self._encode(y))
        try:
            fit = base_fit(Xt, yt, self._problem, **self._options[1])
        except ValueError as e:
            raise ValueError(f"task {label!r}: {e}") from None
        return fit.alpha, fit.alpha / self.preprocess_["coupling_scale"], fit.gamma

    def _make_learner(self, dim, phi):
        constant = 1 if phi is not None and self._options[3]["constant"] != 0 else 0
        return self._learner(dim, 0 if phi is None else len(phi), seed=self._options[4],
                             constant_features=constant, **self._options[0])

    # ---- the models
    def _theta(self, task_id):
        c = self.preprocess_["coupling_scale"]
        return raw_model(self.preprocess_, c * self.learner_.theta(task_id))

    def _zero_shot_theta(self, descriptor):
        theta, code = self.learner_.zero_shot(self._phi(descriptor), return_code=True)
        return raw_model(self.preprocess_, self.preprocess_["coupling_scale"] * theta), code

    def _task_id(self, task):
        check_is_fitted(self, "learner_")
        try:
            return self._ids[task]
        except (KeyError, TypeError):
            raise ValueError(f"task {task!r} was never given to this {type(self).__name__}") \
                from None

    def _row_margins(self, X, task=None):
        """The margins of X's rows: task `task`'s model, or (layout) each row's task's, the
        zero-shot model from its descriptor for a task never given (TaDeLL, TaDeMTL)."""
        check_is_fitted(self, "learner_")
        if task is not None:
            X = v.features(X, n_features=self._d)
            return _margins(v.with_constant(X), self._theta(self._task_id(task)))
        if not self._layout:
            raise ValueError("task: this estimator was fitted on lists of tasks; give the task")
        labels, D, F = _layout.split(self, X, reset=False)
        out = np.empty(len(F))
        for t, rows, m in _layout.groups(labels, D):
            if t in self._ids:
                theta = self._theta(self._ids[t])
            elif self._uses_descriptors:
                theta = self._zero_shot_theta(m)[0]
            else:
                raise ValueError(f"task_column: task {t!r} was never given to this "
                                 f"{type(self).__name__}, which has no zero-shot model")
            out[rows] = _margins(v.with_constant(F[rows]), theta)
        return out

    def predict(self, X, task=None):
        """Each row's model on X (the layout), or task `task`'s on the features X."""
        m = self._row_margins(X, task)
        return m if self._problem == "regression" else self._labels(m)

    # ---- fitted attributes, in tasks_ order
    @property
    def tasks_(self):
        """The task labels, in the learner's task order."""
        check_is_fitted(self, "learner_")
        return sorted(self._ids, key=self._ids.get)

    def _stack(self, per_task):
        return np.array([per_task(self._ids[t]) for t in self.tasks_])

    @property
    def coef_(self):
        """(T, d): each task's model of the raw data (Eq. P4) without its intercept."""
        return self._stack(self._theta)[:, :-1]

    @property
    def intercept_(self):
        """(T,): each task's intercept (raw data)."""
        return self._stack(self._theta)[:, -1]

    @property
    def codes_(self):
        """(T, k): the tasks' codes s(t)."""
        codes = self.learner_.codes
        return self._stack(lambda i: codes[i])

    @property
    def alphas_(self):
        """(T, d + 1): the tasks' single-task models alpha~(t) of the preprocessed data."""
        return self._stack(lambda i: self._alphas[i])

    @property
    def L_(self):
        """(d + 1, k): the shared basis (preprocessed data, coupling scale)."""
        check_is_fitted(self, "learner_")
        return self.learner_.L


class _TaskScore:
    """score with an optional task (before the scikit-learn mixin in the bases)."""

    def score(self, X, y, task=None):
        """The layout: r2_score (regressors) or accuracy over X's rows. With `task`: the
        CLI's explained variance or accuracy of that task's model (Eq. S7-S9)."""
        if task is None:
            return super().score(X, y)
        X = v.features(X, n_features=self._d)
        metric = "explained_variance" if self._problem == "regression" else "accuracy"
        y = self._encode(v.target(y, len(X), self._problem == "regression"))
        return evaluate(v.with_constant(X), y, self._theta(self._task_id(task)),
                        self._problem)[metric]


class _ClassifierMethods(_TaskScore):
    def decision_function(self, X, task=None):
        """The margins (log-odds of classes_[1]); X and task as in predict."""
        return self._row_margins(X, task)

    def predict_proba(self, X, task=None):
        """(n, 2): P(classes_[0]), P(classes_[1])."""
        return _proba(self._row_margins(X, task))

    def predict_log_proba(self, X, task=None):
        return _log_proba(self._row_margins(X, task))


class _DescriptorMixin:
    @property
    def D_(self):
        """(dm + 1, k): the descriptor basis (its last row for descriptor_constant)."""
        check_is_fitted(self, "learner_")
        return self.learner_.D

    @property
    def zero_shot_mu_(self):
        check_is_fitted(self, "learner_")
        return self.learner_.zero_shot_mu

    def zero_shot(self, descriptor):
        """A fitted single-task model for a task known only by its (raw) descriptor (Alg. 2):
        coef_, intercept_ of the raw data, code_ = s~."""
        check_is_fitted(self, "learner_")
        theta, code = self._zero_shot_theta(descriptor)
        return _zero_shot_model(self, theta, code)
