"""One fit of a trial re-computed from the raw data (docs/supervised.md,
"The protocol", steps 3-6): the training tasks it learns from (`seen`,
positions into the split's training tasks), their first n training rows
(None: all), the preprocessing fitted on those raw rows only, every task's
training part transformed by it, the base fits, and the models of every
method that needs no learner."""
import numpy as np

from . import protocol as pr

# The methods whose every score a re-computation from the data reproduces
# (the learners' models are read from models/, saved for the learning and
# zero-shot fit only).
DETERMINISTIC = ("single_task", "pooled", "mean", "nearest", "constant", "descriptor_ridge")


def first_seen(stream, count):
    """The first `count` distinct positions of the stream, ascending."""
    seen = []
    for pos in stream:
        if len(seen) == count:
            break
        if pos not in seen:
            seen.append(pos)
    return sorted(seen)


def tasks_seen_counts(fractions, train):
    """max(1, round(share x training tasks)), halves rounded away from 0."""
    return [max(1, int(np.floor(f * train + 0.5))) for f in fractions]


class Fit:
    def __init__(self, cfg, problem, data, split, phi, seen, n):
        self.cfg, self.problem = cfg, problem
        self.train = [split["train"][i] for i in seen]
        self.test = list(split["test"])

        def raw(name):
            rows = split["rows"][name]["train"]
            return data.part(name, rows if n is None else rows[:n])

        raw_train = [raw(t) for t in self.train]
        self.stats = pr.fit_stats(cfg, problem, raw_train)
        self.parts = [pr.transform(self.stats, x, y, problem) for x, y in raw_train]
        self.fits = [pr.base_fit(cfg, problem, x, y) for x, y in self.parts]
        self.test_fits = [pr.base_fit(cfg, problem, *pr.transform(self.stats, *raw(t), problem))
                          for t in self.test]
        self.phi = [phi[t] for t in self.train]
        self.test_phi = [phi[t] for t in self.test]
        self.eval = {}
        for t in self.train + self.test:
            x, y = data.part(t, split["rows"][t]["eval"])
            self.eval[t] = (pr.transform(self.stats, x, y, problem)[0], y)
        self._pooled = None

    def alphas(self):
        return [f[0] for f in self.fits]

    def pooled(self):
        if self._pooled is None:
            x = np.vstack([p[0] for p in self.parts])
            y = np.concatenate([p[1] for p in self.parts])
            self._pooled = pr.base_fit(self.cfg, self.problem, x, y)[0]
        return self._pooled

    def ridge_w(self):
        """descriptor_ridge's W, fit on alpha~ / c (Eq. P3) and Gamma."""
        o = self.cfg["descriptor_ridge"]
        const = 1 if self.cfg["descriptor"]["constant"] != 0 else 0
        feats = [q[:len(q) - const] for q in self.phi]
        return pr.descriptor_ridge([a / self.stats.c for a in self.alphas()],
                                   [f[1] for f in self.fits], feats, float(o["ridge"]),
                                   bool(o["gamma_weighted"])), const

    def learning(self, method):
        """The transformed models of the training tasks, or None."""
        return self.alphas() if method == "single_task" else None

    def zero_shot(self, method):
        """The transformed models of the test tasks, or None (a learner)."""
        k = len(self.test)
        if method == "single_task":
            return [f[0] for f in self.test_fits]
        if method == "pooled":
            return [self.pooled()] * k
        if method == "mean":
            return [np.mean(self.alphas(), axis=0)] * k
        if method == "nearest":
            return [self.alphas()[pr.nearest(self.phi, q)] for q in self.test_phi]
        if method == "constant":
            ys = np.concatenate([p[1] for p in self.parts])
            return [pr.constant_model(self.problem, ys, len(self.alphas()[0]))] * k
        if method == "descriptor_ridge":
            w, const = self.ridge_w()
            return [self.stats.c * (w @ np.append(q[:len(q) - const], 1.0))
                    for q in self.test_phi]
        return None

    def scores(self, name, theta):
        """S6-S9 of a transformed model on a task's evaluation rows."""
        xt, y = self.eval[name]
        return pr.scores(self.problem, y, pr.predictions(self.stats, xt, theta, self.problem))
