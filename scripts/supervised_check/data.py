"""The data of a supervised run, read raw from its config (data.csv: the
file, the task column, the features, the target and the descriptor entries).
No preprocessing happens here: protocol.py and baselines.py do their own."""
import csv
import gzip
import os
import re

import numpy as np

AGGREGATES = {"mean": np.mean, "std": np.std, "min": np.min, "max": np.max}


def expand(names):
    """x1..x3 -> x1, x2, x3 (keeping the width of the first number);
    mean(x1..x3) -> mean(x1), mean(x2), mean(x3)."""
    out = []
    for n in names:
        m = re.fullmatch(r"(.*?)(\d+)\.\.(.*?)(\d+)", n)
        if m and m.group(1) == m.group(3):
            width = len(m.group(2)) if m.group(2).startswith("0") else 1
            for i in range(int(m.group(2)), int(m.group(4)) + 1):
                out.append("%s%0*d" % (m.group(1), width, i))
        else:
            agg = re.fullmatch(r"(mean|std|min|max)\((.*)\)", n)
            if agg and ".." in agg.group(2):
                out += ["%s(%s)" % (agg.group(1), c) for c in expand([agg.group(2)])]
            else:
                out.append(n)
    return out


def read_csv(path):
    """(header, rows) of a .csv or .csv.gz file, blank lines skipped."""
    with open(path, "rb") as f:
        compressed = f.read(2) == b"\x1f\x8b"
    opener = gzip.open if compressed else open
    with opener(path, "rt") as f:
        rows = [r for r in csv.reader(f) if r and any(c.strip() for c in r)]
    header = [h.strip() for h in rows[0]]
    return header, [[c.strip() for c in r] for r in rows[1:]]


class Data:
    """x[name]: the raw features (no constant column), y[name]: the target,
    desc[name]: the raw descriptor; rows of a task in file order."""

    def __init__(self, cfg, root):
        c = cfg["data"]["csv"]
        header, rows = read_csv(os.path.join(root, c["file"]))
        col = {h: i for i, h in enumerate(header)}
        features = expand(c["features"])
        by_task = {}
        for r in rows:
            by_task.setdefault(r[col[c["task"]]], []).append(r)
        self.names = list(by_task)
        self.x = {t: np.array([[float(r[col[f]]) for f in features] for r in rs]).reshape(
            len(rs), len(features)) for t, rs in by_task.items()}
        self.y = {t: np.array([float(r[col[c["target"]]]) for r in rs]) for t, rs in by_task.items()}
        desc = {t: [] for t in by_task}
        for entry in expand(c.get("descriptor", [])):
            agg = re.fullmatch(r"(mean|std|min|max)\((.*)\)", entry)
            for t, rs in by_task.items():
                if entry == "rows":
                    desc[t].append(float(len(rs)))
                elif agg:
                    v = np.array([float(r[col[agg.group(2)]]) for r in rs])
                    desc[t].append(float(AGGREGATES[agg.group(1)](v)))
                else:
                    desc[t].append(float(rs[0][col[entry]]))
        if c.get("descriptor_file"):
            dh, drows = read_csv(os.path.join(root, c["descriptor_file"]))
            dcol = {h: i for i, h in enumerate(dh)}
            keyed = {r[dcol[c["task"]]]: r for r in drows}
            for t in by_task:
                for name in expand(c["descriptor_columns"]):
                    desc[t].append(float(keyed[t][dcol[name]]))
        self.desc = {t: np.array(v) for t, v in desc.items()}

    def part(self, name, rows):
        """(X, y) of a task's rows (indices within the task)."""
        rows = np.asarray(rows, dtype=int)
        return self.x[name][rows], self.y[name][rows]


def phis(cfg, desc, names, train_names):
    """phi(m(t)) of `names`: the descriptor standardised by the training
    tasks' mean and population s.d. (an entry equal on every training task
    only centred), then descriptor.constant appended (none when 0)."""
    d = cfg["descriptor"]
    tr = np.vstack([desc[t] for t in train_names])
    mean, sd = np.zeros(tr.shape[1]), np.ones(tr.shape[1])
    if d["transform"] == "standardize":
        mean = tr.mean(axis=0)
        spread = tr.max(axis=0) > tr.min(axis=0)
        sd = np.where(spread, tr.std(axis=0), 1.0)
    out = {}
    for t in names:
        v = (desc[t] - mean) / sd
        out[t] = np.append(v, d["constant"]) if d["constant"] != 0 else v
    return out
