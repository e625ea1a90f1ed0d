"""The multi-task estimators of tadell.supervised: online and batch, regressor and classifier.

Their conventions are _supervised_learners.py's; docs/python.md says how to use
them. Constructors hold the hyper-parameters only (scikit-learn's rule).
"""

import numpy as np
from sklearn.base import ClassifierMixin, RegressorMixin

from . import GoMtl, PgElla, TaDeLL, TaDeMtl
from . import _validate as v
from ._supervised_learners import _ClassifierMethods, _DescriptorMixin, _MultiTask, _TaskScore


class _Online(_MultiTask):
    def fit(self, X, y, tasks=None, descriptors=None, stream=None, classes=None):
        """A fresh learner, then one presentation per task: the layout's tasks in the order
        of first appearance, or the lists' tasks in `stream` order (positions into the
        lists; default each once in order). The preprocessing and descriptor statistics
        come from every task given, as in a CLI trial."""
        for key in [k for k in vars(self) if k.endswith("_") or k.startswith("_")]:
            del self.__dict__[key]
        given = self._tasks_of(X, y, tasks, descriptors, reset=True)
        order = range(len(given)) if stream is None else list(stream)
        for pos in order:
            v.whole("stream", pos, 0, len(given) - 1)
        self._start(given, classes)
        fits = [self._fit_task(t, X_, y_) for t, X_, y_, _ in given]
        phis = [self._phi(m) for _, _, _, m in given] if self._uses_descriptors else None
        for pos in order:
            self._present(given[pos][0], fits[pos], None if phis is None else phis[pos])
        return self

    def partial_fit(self, X, y, task=None, descriptor=None, classes=None):
        """One presentation of each task of the layout X (in the order of first appearance),
        or (with `task`) of task `task` with its features X and descriptor (Alg. 1).

        A task given again replaces its earlier contribution. The first call fixes the
        options, classes_ (from `classes`, or y) and the preprocessing and descriptor
        statistics (of its rows and tasks); a later call after set_params is refused (fit
        starts afresh with the new parameters)."""
        first = not hasattr(self, "learner_")
        if not first and repr(sorted(self.get_params(deep=False).items())) != self._params:
            raise ValueError("set_params after partial_fit: the parameters changed since the "
                             "first partial_fit; call fit to start afresh with them")
        if task is None:
            if not first and not self._layout:
                raise ValueError("task: this estimator was given tasks one by one; give task")
            given = self._tasks_of(X, y, None, None, reset=first)
        else:
            X = v.features(X, n_features=None if first else self._d)
            if not first and self._layout:
                raise ValueError("task: this estimator was given the 2-D layout; X must be it")
            given = self._tasks_of([X], [y], [task], None if descriptor is None else [descriptor],
                                   reset=first)
        if first:
            self._start(given, classes)
        work = [(t, self._fit_task(t, X_, y_), self._phi(m)) for t, X_, y_, m in given]
        for t in {t for t, _, _ in work}:  # refuses a mix of label kinds before any update
            self._check_label_kind(t)
        for t, fit, phi in work:
            self._present(t, fit, phi)
        return self

    def _present(self, task, fit, phi):
        alpha, scaled, gamma = fit
        task_id = self._new_id(task)
        if not hasattr(self, "learner_"):
            learner = self._make_learner(len(alpha), phi)
            learner.update(task_id, scaled, gamma, phi)
            self.learner_ = learner
        else:
            self.learner_.update(task_id, scaled, gamma, phi)
        self._ids[task] = task_id
        self._alphas[task_id] = alpha

    def _check_label_kind(self, task):
        whole = isinstance(task, (int, np.integer)) and not isinstance(task, bool)
        if self._ids and task not in self._ids and whole != self._whole_labels:
            raise ValueError("task: whole-number labels and other labels cannot be mixed in "
                             f"one estimator (got {task!r} after {next(iter(self._ids))!r})")
        if whole:
            v.whole("task", task, 0, 2 ** 30 - 1)
        return whole

    def _new_id(self, task):
        """A whole-number label (>= 0) is the learner's task number (a stream numbered as the
        CLI's gives the CLI's models); other labels are numbered in the order first seen."""
        if task in self._ids:
            return self._ids[task]
        whole = self._check_label_kind(task)
        self._whole_labels = whole
        return int(task) if whole else len(self._ids)


class _Batch(_MultiTask):
    _batch = True

    def fit(self, X, y, tasks=None, descriptors=None, classes=None):
        """All tasks at once: the layout's in the order of first appearance, or the lists'
        (tasks their labels, default 0..T-1; descriptors (T, dm)); learner task t is the
        t-th."""
        for key in [k for k in vars(self) if k.endswith("_") or k.startswith("_")]:
            del self.__dict__[key]
        given = self._tasks_of(X, y, tasks, descriptors, reset=True)
        self._start(given, classes)
        fits = [self._fit_task(t, X_, y_) for t, X_, y_, _ in given]
        phis = np.array([self._phi(m) for _, _, _, m in given]) if self._uses_descriptors \
            else None
        learner = self._make_learner(len(fits[0][0]), None if phis is None else phis[0])
        learner.fit(np.array([f[1] for f in fits]), np.array([f[2] for f in fits]), phis)
        self.learner_ = learner
        self._ids = {t: i for i, (t, _, _, _) in enumerate(given)}
        self._alphas = {i: f[0] for i, f in enumerate(fits)}
        self.objective_ = np.array(learner.objective)
        self.n_iter_ = max(1, len(self.objective_))
        return self


class EllaRegressor(_TaskScore, RegressorMixin, _Online):
    """ELLA (Ruvolo & Eaton 2013) on regression tasks: PG-ELLA's online basis update."""
    _learner, _problem = PgElla, "regression"

    def __init__(self, k=4, mu=1.0, lam=1e-3, init_scale=1.0, beta=1e-3, lasso=None,
                 preprocess_features="standardize", preprocess_target="center",
                 penalize_intercept=False, task_column=0, descriptor_columns=None,
                 random_state=0):
        _store(self, locals())


class EllaClassifier(_ClassifierMethods, ClassifierMixin, _Online):
    """ELLA on binary classification tasks (L2-logistic base learner)."""
    _learner, _problem = PgElla, "classification"

    def __init__(self, k=4, mu=1.0, lam=1e-3, init_scale=1.0, C=1.0, base_tol=1e-10,
                 base_max_iter=100, lasso=None, preprocess_features="standardize",
                 penalize_intercept=False, task_column=0, descriptor_columns=None,
                 random_state=0):
        _store(self, locals())


class TaDeLLRegressor(_DescriptorMixin, _TaskScore, RegressorMixin, _Online):
    """TaDeLL (Alg. 1 and 2) on regression tasks, zero-shot models from descriptors."""
    _learner, _problem, _uses_descriptors = TaDeLL, "regression", True

    def __init__(self, k=4, mu=1.0, lam=1e-3, init_scale=1.0, rho="auto", rho_scale=1.0,
                 zero_shot_mu="auto", beta=1e-3, descriptor_transform="standardize",
                 descriptor_constant=1.0, lasso=None, preprocess_features="standardize",
                 preprocess_target="center", penalize_intercept=False, task_column=0,
                 descriptor_columns=None, random_state=0):
        _store(self, locals())


class TaDeLLClassifier(_DescriptorMixin, _ClassifierMethods, ClassifierMixin, _Online):
    """TaDeLL on binary classification tasks, zero-shot models from descriptors."""
    _learner, _problem, _uses_descriptors = TaDeLL, "classification", True

    def __init__(self, k=4, mu=1.0, lam=1e-3, init_scale=1.0, rho="auto", rho_scale=1.0,
                 zero_shot_mu="auto", C=1.0, base_tol=1e-10, base_max_iter=100,
                 descriptor_transform="standardize", descriptor_constant=1.0, lasso=None,
                 preprocess_features="standardize", penalize_intercept=False, task_column=0,
                 descriptor_columns=None, random_state=0):
        _store(self, locals())


class GoMtlRegressor(_TaskScore, RegressorMixin, _Batch):
    """GO-MTL (Kumar & Daume 2012), the batch shared basis, on regression tasks."""
    _learner, _problem = GoMtl, "regression"

    def __init__(self, k=4, mu=1.0, lam=1e-3, init_scale=1.0, tol=1e-8, max_iter=100,
                 beta=1e-3, lasso=None, preprocess_features="standardize",
                 preprocess_target="center", penalize_intercept=False, task_column=0,
                 descriptor_columns=None, random_state=0):
        _store(self, locals())


class GoMtlClassifier(_ClassifierMethods, ClassifierMixin, _Batch):
    """GO-MTL on binary classification tasks."""
    _learner, _problem = GoMtl, "classification"

    def __init__(self, k=4, mu=1.0, lam=1e-3, init_scale=1.0, tol=1e-8, max_iter=100, C=1.0,
                 base_tol=1e-10, base_max_iter=100, lasso=None,
                 preprocess_features="standardize", penalize_intercept=False, task_column=0,
                 descriptor_columns=None, random_state=0):
        _store(self, locals())


class TaDeMtlRegressor(_DescriptorMixin, _TaskScore, RegressorMixin, _Batch):
    """TaDeMTL, the batch coupled bases, on regression tasks, with zero-shot models."""
    _learner, _problem, _uses_descriptors = TaDeMtl, "regression", True

    def __init__(self, k=4, mu=1.0, lam=1e-3, init_scale=1.0, rho="auto", rho_scale=1.0,
                 zero_shot_mu="auto", tol=1e-8, max_iter=100, beta=1e-3,
                 descriptor_transform="standardize", descriptor_constant=1.0, lasso=None,
                 preprocess_features="standardize", preprocess_target="center",
                 penalize_intercept=False, task_column=0, descriptor_columns=None,
                 random_state=0):
        _store(self, locals())


class TaDeMtlClassifier(_DescriptorMixin, _ClassifierMethods, ClassifierMixin, _Batch):
    """TaDeMTL on binary classification tasks, with zero-shot models."""
    _learner, _problem, _uses_descriptors = TaDeMtl, "classification", True

    def __init__(self, k=4, mu=1.0, lam=1e-3, init_scale=1.0, rho="auto", rho_scale=1.0,
                 zero_shot_mu="auto", tol=1e-8, max_iter=100, C=1.0, base_tol=1e-10,
                 base_max_iter=100, descriptor_transform="standardize", descriptor_constant=1.0,
                 lasso=None, preprocess_features="standardize", penalize_intercept=False,
                 task_column=0, descriptor_columns=None, random_state=0):
        _store(self, locals())


def _store(self, args):
    for key, value in args.items():
        if key not in ("self", "__class__"):
            setattr(self, key, value)


__all__ = ["EllaRegressor", "EllaClassifier", "TaDeLLRegressor", "TaDeLLClassifier",
           "GoMtlRegressor", "GoMtlClassifier", "TaDeMtlRegressor", "TaDeMtlClassifier"]
