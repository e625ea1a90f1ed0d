"""tadell: lifelong reinforcement learning with task descriptors.

The learners (PgElla, TaDeLL, GoMtl, TaDeMtl), the domains, policy gradient
and the LASSO of the tadell C++ library, with NumPy arrays in and out and the
CLI's options, defaults and random streams (docs/python.md); the supervised
family with scikit-learn style estimators in tadell.supervised.
"""

import sys as _sys

try:
    from . import _tadell
except ImportError as _e:  # most often: the module was built for another interpreter
    import glob as _glob
    import os as _os
    _built = sorted(_os.path.basename(p) for p in
                    _glob.glob(_os.path.join(_os.path.dirname(__file__), "_tadell*.so")))
    raise ImportError(
        f"tadell's compiled part could not be loaded into Python "
        f"{_sys.version_info.major}.{_sys.version_info.minor} ({_sys.executable}): "
        f"{_e}. It was built as {', '.join(_built) or 'nothing'}; use the interpreter it was "
        "built for (its cpython-3XY tag), or rebuild with that interpreter: "
        "pip install --no-build-isolation . with it, or cmake -DPython_EXECUTABLE=...") from None
from ._tadell import (DescriptorMap, Domain, PolicyGradient, Task, domain_names, enac,
                      hessian_gamma, lasso, learner_seed, lifelong_schedule, method_names,
                      reinforce)

__version__ = _tadell.__version__

__all__ = [
    "PgElla", "Ella", "TaDeLL", "GoMtl", "TaDeMtl", "Learner", "Domain", "Task",
    "PolicyGradient", "DescriptorMap", "lasso", "domain_names", "domain_specs",
    "method_names", "enac", "reinforce", "hessian_gamma", "learner_seed", "descriptor_map",
    "lifelong_schedule", "results", "supervised",
]


class Learner:
    """A dictionary learner of the registry by its config name (e.g. 'tadell').

    policy_dim is d = ds * da; descriptor_dim is dm (required by methods that use
    descriptors); seed is the learner's own stream root (a CLI trial's is
    tadell.learner_seed(seed, trial, method)); theta_init the policy of tasks
    never seen (zeros). The keyword options are the method's config section
    (k, mu, lambda, init_scale, rho, rho_scale, zero_shot_mu, lasso=dict(...)),
    with the CLI's defaults.
    """

    def __init__(self, method, policy_dim, descriptor_dim=0, seed=0, theta_init=None,
                 constant_features=0, **options):
        self._impl = _tadell._Learner(method, policy_dim, descriptor_dim, seed, theta_init,
                                      constant_features, options)
        self._args = (method, policy_dim, descriptor_dim, seed, theta_init, constant_features,
                      dict(options))
        self._history = []  # every observation in order: what pickling replays

    def _observe(self, task, alpha, gamma, phi):
        import numpy as np
        self._impl.observe(task, alpha, gamma, phi)
        self._history.append((task, np.array(alpha, dtype=float), np.array(gamma, dtype=float),
                              None if phi is None else np.array(phi, dtype=float)))

    # Pickling (pickle, copy.deepcopy, joblib): the constructor's arguments and
    # every observation; unpickling replays them into a new learner, which is
    # then the same bit for bit (the learners are deterministic given their
    # seed), so it predicts the same and continues updating to the same bases.
    def __getstate__(self):
        return {"args": self._args, "history": self._history,
                "finished": getattr(self, "_fitted", None)}

    def __setstate__(self, state):
        method, policy_dim, descriptor_dim, seed, theta_init, constant, options = state["args"]
        Learner.__init__(self, method, policy_dim, descriptor_dim, seed, theta_init, constant,
                         **options)
        for task, alpha, gamma, phi in state["history"]:
            self._observe(task, alpha, gamma, phi)
        if state["finished"] is not None:
            if state["finished"]:
                self._impl.finish()
            self._fitted = state["finished"]

    @property
    def method(self):
        return self._impl.method

    @property
    def options(self):
        """Every option's value, defaults included."""
        return self._impl.options()

    @property
    def L(self):
        return self._impl.model()["L"]

    @property
    def D(self):
        return self._impl.model()["D"]

    @property
    def codes(self):
        """{task: s(task)} of every task seen."""
        return self._impl.model()["codes"]

    @property
    def rhos(self):
        return self._impl.model()["rhos"]

    @property
    def zero_shot_mu(self):
        return self._impl.model()["zero_shot_mu"]

    @property
    def tasks(self):
        return sorted(self._impl.tasks)

    def theta(self, task):
        """theta(task) = L s(task); KeyError for a task never seen."""
        return self._impl.theta(task)

    def zero_shot(self, phi, return_code=False):
        """Alg. 2: theta~ = L s~ with s~ the LASSO code of phi on D."""
        theta, code = self._impl.zero_shot(phi)
        return (theta, code) if return_code else theta

    def __repr__(self):
        return f"{type(self).__name__}({self.options})"


class _Online(Learner):
    _method = None

    def __init__(self, policy_dim, descriptor_dim=0, seed=0, theta_init=None,
                 constant_features=0, **options):
        super().__init__(self._method, policy_dim, descriptor_dim, seed, theta_init,
                         constant_features, **options)

    def update(self, task, alpha, gamma, phi=None):
        """One presentation of task `task` with its alpha, Gamma (and phi).

        Gamma must be symmetric positive semi-definite (ValueError naming the task)."""
        self._observe(task, alpha, gamma, phi)
        return self


class _Batch(Learner):
    _method = None

    def __init__(self, policy_dim, descriptor_dim=0, seed=0, theta_init=None,
                 constant_features=0, **options):
        super().__init__(self._method, policy_dim, descriptor_dim, seed, theta_init,
                         constant_features, **options)
        self._fitted = False

    def fit(self, alphas, gammas, phis=None):
        """Fits tasks 0..T-1 at once: alphas (T, d), gammas (T, d, d), phis (T, dm)."""
        if self._fitted:
            raise ValueError(f"{type(self).__name__} is fitted already; make a new one")
        import numpy as np

        def real(name, value):
            value = np.asarray(value)
            if np.iscomplexobj(value):
                raise TypeError(f"{name} must be real, got a complex array")
            try:
                return value.astype(float)
            except (TypeError, ValueError) as e:
                raise TypeError(f"{name} must be an array of numbers ({e})") from None

        alphas, gammas = real("alphas", alphas), real("gammas", gammas)
        if alphas.ndim != 2 or len(alphas) == 0:
            raise ValueError(f"alphas must be a non-empty (T, d) array, got shape {alphas.shape}")
        if gammas.ndim != 3 or len(gammas) != len(alphas):
            raise ValueError(f"gammas must be a (T, d, d) array with T = {len(alphas)}, "
                             f"got shape {gammas.shape}")
        if phis is not None:
            phis = real("phis", phis)
            if phis.ndim != 2 or len(phis) != len(alphas):
                raise ValueError(f"phis must be a (T, dm) array with T = {len(alphas)}, "
                                 f"got shape {phis.shape}")
        for t in range(len(alphas)):
            self._observe(t, alphas[t], gammas[t], None if phis is None else phis[t])
        self._impl.finish()
        self._fitted = True
        return self

    @property
    def objective(self):
        """J after each alternation."""
        return self._impl.model()["objective"]

    def _require_fitted(self):
        if not self._fitted:
            raise ValueError(f"{type(self).__name__} is not fitted; call fit first")

    def theta(self, task):
        self._require_fitted()
        return super().theta(task)

    def zero_shot(self, phi, return_code=False):
        self._require_fitted()
        return super().zero_shot(phi, return_code)


class PgElla(_Online):
    """PG-ELLA (Bou Ammar et al. 2014): online shared basis L, sparse codes."""
    _method = "pg_ella"


# The policy-gradient ELLA; the supervised ELLA (Ruvolo & Eaton 2013) is not
# this class.
Ella = PgElla


class TaDeLL(_Online):
    """TaDeLL (Alg. 1 and 2): coupled dictionaries [L; D], zero-shot policies."""
    _method = "tadell"


class GoMtl(_Batch):
    """GO-MTL (Kumar & Daume 2012): the batch shared basis."""
    _method = "go_mtl"


class TaDeMtl(_Batch):
    """TaDeMTL: the batch counterpart of TaDeLL, with zero-shot policies."""
    _method = "tademtl"


def domain_specs():
    """{name: spec} of every registered domain."""
    return {name: Domain(name).spec for name in domain_names()}


def descriptor_map(domain, train_tasks, **options):
    """phi(m): transform ('range', 'raw', 'standardize'), features, constant."""
    return DescriptorMap(domain, list(train_tasks), **options)


from . import results  # noqa: E402
from . import supervised  # noqa: E402
