"""The multi-task input layout of tadell.supervised's estimators (docs/python.md).

One 2-D X (a DataFrame or an array) holds every task's rows: the column
`task_column` (a name, or a position) the task label of each row, the
columns `descriptor_columns` the task's descriptor (equal on each of its
rows; the task column may be one of them, a numeric label that describes its
task), the other columns the features. Or, the list-of-tasks form: a list
of per-task 2-D feature arrays with their labels and descriptors apart.
"""

import numbers

import numpy as np
from sklearn.utils.validation import check_array

from . import _validate as v


def is_task_list(X):
    """True for the list-of-tasks form: a list or tuple of 2-D arrays."""
    if not isinstance(X, (list, tuple)) or not X:
        return False
    first = X[0]
    return hasattr(first, "columns") or np.ndim(first) == 2


def _positions(est, columns, width):
    """The positions of task_column and descriptor_columns in X (columns: its names or None)."""
    def position(name, c):
        if isinstance(c, str):
            if columns is None or c not in columns:
                raise ValueError(f"{name}: X has no column {c!r}")
            return columns.index(c)
        if isinstance(c, (bool, np.bool_)) or not isinstance(c, numbers.Integral):
            raise ValueError(f"{name} must be a column name or position, got {c!r}")
        if not -width <= c < width:
            raise ValueError(f"{name}: X has {width} feature(s), no column {c}")
        return int(c) % width

    task = position("task_column", est.task_column)
    desc = est.descriptor_columns
    if desc is None:
        desc = []
    elif isinstance(desc, (str, numbers.Integral)):
        raise ValueError(f"descriptor_columns must be a list of columns, got {desc!r}")
    desc = [position("descriptor_columns", c) for c in desc]
    if len(set(desc)) != len(desc):
        raise ValueError("descriptor_columns must name distinct columns")
    if est._uses_descriptors and not desc:
        raise ValueError(f"descriptor_columns: {type(est).__name__} needs the descriptor "
                         "columns of X")
    rest = [j for j in range(width) if j != task and j not in desc]  # the task column may
    # also be a descriptor (a numeric label that describes its task)
    if not rest:
        raise ValueError(f"X has {width} feature(s), but {type(est).__name__} needs at least "
                         "one feature column beside the task and descriptor columns")
    return task, desc, rest


def split(est, X, reset):
    """(labels, descriptors (n, dm) or None, features (n, d)) of the layout X."""
    if hasattr(X, "columns") and hasattr(X, "iloc"):
        est._check_feature_names(X, reset=reset)
        est._check_n_features(X, reset=reset)
        columns = list(X.columns)
        task, desc, rest = _positions(est, columns, len(columns))
        labels = X.iloc[:, task].to_numpy()
        D = X.iloc[:, desc].to_numpy() if desc else None
        F = X.iloc[:, rest]
    else:
        est._check_feature_names(X, reset=reset)
        A = check_array(X, dtype=None, force_all_finite=False, ensure_min_features=1)
        est._check_n_features(A, reset=reset)
        task, desc, rest = _positions(est, None, A.shape[1])
        labels, D, F = A[:, task], (A[:, desc] if desc else None), A[:, rest]
    F = v.features(F)
    if D is not None:
        D = check_array(D, dtype=np.float64, input_name="descriptor_columns")
    if not est._uses_descriptors:
        D = None
    return labels, D, F


def groups(labels, D):
    """[(label, rows, descriptor or None)] in the order of first appearance."""
    index = {}
    for i, t in enumerate(labels.tolist() if hasattr(labels, "tolist") else list(labels)):
        v.task_label(t, "task_column")
        index.setdefault(t, []).append(i)
    out = []
    for t, rows in index.items():
        rows = np.array(rows)
        m = None
        if D is not None:
            m = D[rows[0]]
            if not np.all(D[rows] == m):
                raise ValueError(f"descriptor_columns: task {t!r} has different descriptors on "
                                 "different rows")
        out.append((t, rows, m))
    return out
