"""Checks of the estimators' hyper-parameters, labels and inputs (tadell.supervised).

Every refusal is a ValueError whose message names the parameter. Hyper-
parameters are checked at fit (scikit-learn's rule: the constructor only
stores them); numpy scalars are accepted wherever a Python number is.
"""

import numbers

import numpy as np
from sklearn.utils.validation import check_array, column_or_1d


def whole(name, value, lo, hi=None):
    """A whole number in [lo, hi] (bool and None refused), as int."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        if isinstance(value, (numbers.Real, np.floating)) and not isinstance(value, bool) and \
                np.isfinite(value) and float(value) == int(value):
            value = int(value)
        else:
            raise ValueError(f"{name} must be a whole number, got {value!r}")
    value = int(value)
    if value < lo or (hi is not None and value > hi):
        bound = f">= {lo}" if hi is None else f"in [{lo}, {hi}]"
        raise ValueError(f"{name} must be {bound}, got {value}")
    return value


def real(name, value, lo=None, positive=False):
    """A finite number (>= lo; > 0 when positive), as float."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (numbers.Real, np.floating)):
        raise ValueError(f"{name} must be a number, got {value!r}")
    value = float(value)
    if not np.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value}")
    if positive and value <= 0:
        raise ValueError(f"{name} must be > 0, got {value}")
    if lo is not None and value < lo:
        raise ValueError(f"{name} must be >= {lo}, got {value}")
    return value


def auto_or_real(name, value, lo=0.0):
    """'auto' or a finite number >= lo."""
    if isinstance(value, str):
        if value != "auto":
            raise ValueError(f"{name} must be 'auto' or a number, got {value!r}")
        return value
    return real(name, value, lo)


def choice(name, value, choices):
    if not isinstance(value, str) or value not in choices:
        raise ValueError(f"{name} must be one of {', '.join(map(repr, choices))}, got {value!r}")
    return value


def flag(name, value):
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be True or False, got {value!r}")
    return bool(value)


def lasso(value):
    """None (the CLI's LASSO defaults) or a dict of tolerance, max_iterations."""
    if value is None:
        return {}
    if not isinstance(value, dict) or not set(value) <= {"tolerance", "max_iterations"}:
        raise ValueError(f"lasso must be None or a dict with keys tolerance, max_iterations, "
                         f"got {value!r}")
    out = {}
    if "tolerance" in value:
        out["tolerance"] = real("lasso['tolerance']", value["tolerance"], positive=True)
    if "max_iterations" in value:
        out["max_iterations"] = whole("lasso['max_iterations']", value["max_iterations"], 1)
    return out


def seed(value):
    return whole("random_state", value, 0, 2 ** 64 - 1)


def task_label(value, name="task"):
    """A task label: hashable, not None, NaN or bool."""
    if value is None:
        raise ValueError(f"{name} must be a label, got None")
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must not be a bool, got {value!r}")
    if isinstance(value, (numbers.Real, np.floating)) and not np.isfinite(value):
        raise ValueError(f"{name} must not be NaN or inf, got {value}")
    try:
        hash(value)
    except TypeError:
        raise ValueError(f"{name} must be hashable, got {type(value).__name__}") from None
    return value.item() if isinstance(value, np.generic) else value


def features(X, name="X", n_features=None):
    """A 2-D float array with at least one row and one column (check_array's rules)."""
    X = check_array(X, dtype=np.float64, ensure_min_features=1, input_name=name)
    if n_features is not None and X.shape[1] != n_features:
        raise ValueError(f"{name} has {X.shape[1]} features, but the estimator is expecting "
                         f"{n_features} features as input")
    return X


def target(y, n, regression, name="y"):
    """y as a 1-D array of n entries (float for regression), finite."""
    y = column_or_1d(y, warn=True)
    if len(y) != n:
        raise ValueError(f"{name} has {len(y)} entries, X {n} rows")
    if regression:
        y = check_array(y, ensure_2d=False, dtype=np.float64, input_name=name)
    else:
        y = check_array(y, ensure_2d=False, dtype=None, input_name=name)
    return y


def with_constant(X):
    return np.hstack([X, np.ones((X.shape[0], 1))])
