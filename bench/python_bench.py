#!/usr/bin/env python3
"""One TaDeLL update and one zero-shot call from Python: the module against a
plain NumPy implementation of the same equations (docs/method.md, sections
4.2-4.4 and 5), written here for the comparison and checked first to give
the same bases, codes and policies (to 1e-9 relative).

Sizes: the shipped settings of each domain (configs/<domain>.yaml: d, k, dm)
and k = 10, d = 50 (dm = 10). Each timing is the median of per-call
perf_counter times over the stream (T tasks, each presented `--passes`
times). The call overhead is the median time of learner.theta(0) (an int in,
a d-vector out), which does no work beyond crossing into the module.

    PYTHONPATH=build/python python3 bench/python_bench.py
"""

import argparse
import statistics
import time

import numpy as np

import tadell


def cd_sweeps(gram, c, mu, s, tolerance, sweeps):
    """Cyclic coordinate descent on s'Gs - 2 s'c + mu ||s||_1; True when converged."""
    g = gram @ s
    for _ in range(sweeps):
        max_change = 0.0
        for i in range(len(c)):
            gii = gram[i, i]
            old = s[i]
            new = 0.0
            if gii > 0:
                z = c[i] - (g[i] - gii * old)
                new = np.sign(z) * max(abs(z) - 0.5 * mu, 0.0) / gii
            delta = new - old
            if delta != 0.0:
                g += delta * gram[:, i]
                s[i] = new
                max_change = max(max_change, abs(delta) * np.sqrt(max(gii, 0.0)))
        if max_change <= tolerance * (1.0 + np.sqrt(max(0.0, s @ g))):
            return True
    return False


def active_set(gram, c, mu, s):
    """The exact solution on the support of s (walking along null vectors of G_SS
    while it is singular), as lasso.cc's polish."""
    s = s.copy()
    for _ in range(len(s) + 1):
        support = np.flatnonzero(s)
        if len(support) == 0:
            return s
        z = np.sign(s[support])
        gss = gram[np.ix_(support, support)]
        values, vectors = np.linalg.eigh(gss)
        if values[0] > 1e-10 * max(values[-1], 1e-300):
            solved = np.linalg.solve(gss, c[support] - 0.5 * mu * z)
            if np.any(solved * z <= 0):
                return s
            s[support] = solved
            return s
        direction = vectors[:, 0] if z @ vectors[:, 0] <= 0 else -vectors[:, 0]
        ss = s[support]
        moving = direction * ss < 0
        if not moving.any():
            return s
        steps = np.where(moving, -ss / np.where(moving, direction, 1.0), np.inf)
        hit = int(np.argmin(steps))
        s[support] = ss + steps[hit] * direction
        s[support[hit]] = 0.0
    return s


def kkt_violation(gram, c, mu, s):
    grad = 2.0 * (gram @ s - c)
    return float(np.max(np.where(s != 0, np.abs(grad + mu * np.sign(s)),
                                 np.maximum(0.0, np.abs(grad) - mu))))


def lasso_cd(gram, c, mu, tolerance=1e-12, max_sweeps=100000):
    """min s'Gs - 2 s'c + mu ||s||_1 (lasso.h): blocks of 200 sweeps, each followed
    by an exact active-set step kept when it meets the optimality conditions."""
    s = np.zeros(len(c))
    objective = lambda v: v @ gram @ v - 2 * v @ c + mu * np.abs(v).sum()  # noqa: E731
    kkt_tolerance = 1e-9 * (1.0 + mu + 2.0 * np.max(np.abs(c)))
    for _ in range(0, max_sweeps, 200):
        if cd_sweeps(gram, c, mu, s, tolerance, 200):
            return s
        polished = active_set(gram, c, mu, s)
        if kkt_violation(gram, c, mu, polished) <= kkt_tolerance:
            return polished
        if objective(polished) < objective(s):
            s = polished
    raise RuntimeError("lasso_cd did not converge")


class OnlineBasis:
    """vec(K) = (A / T + lambda I)^-1 b / T with each task's latest contribution (basis.h)."""

    def __init__(self, rows, k, lam):
        self.rows, self.k, self.lam = rows, k, lam
        self.a = np.zeros((rows * k, rows * k))
        self.b = np.zeros(rows * k)
        self.parts = {}

    def _add(self, part, sign):
        s, beta, weight = part
        self.a += sign * np.kron(np.outer(s, s), weight)
        self.b += sign * np.kron(s, weight @ beta)

    def set(self, task, s, beta, weight):
        if task in self.parts:
            self._add(self.parts[task], -1.0)
        self.parts[task] = (s, beta, weight)
        self._add(self.parts[task], +1.0)

    def solve(self):
        t = max(len(self.parts), 1)
        m = self.a / t + self.lam * np.eye(len(self.b))
        return np.linalg.solve(m, self.b / t).reshape(self.k, self.rows).T


class NumpyTaDeLL:
    """Alg. 1 and 2 with rho(t) = mean(diag(Gamma(t))), zero-shot mu = mu / mean rho."""

    def __init__(self, l0, d0, mu, lam):
        self.l, self.d, self.mu = l0.copy(), d0.copy(), mu
        self.lb = OnlineBasis(l0.shape[0], l0.shape[1], lam)
        self.db = OnlineBasis(d0.shape[0], d0.shape[1], lam)
        self.codes, self.rhos = {}, {}

    def update(self, task, alpha, gamma, phi):
        zero = ~(self.l.any(axis=0) | self.d.any(axis=0))
        if zero.any():
            raise RuntimeError("a zero column would be redrawn (random): choose another stream")
        rho = gamma.diagonal().mean()
        gram = self.l.T @ gamma @ self.l + rho * (self.d.T @ self.d)
        c = self.l.T @ (gamma @ alpha) + rho * (self.d.T @ phi)
        s = lasso_cd(gram, c, self.mu)
        self.codes[task], self.rhos[task] = s, rho
        self.lb.set(task, s, alpha, gamma)
        self.l = self.lb.solve()
        self.db.set(task, s, phi, rho * np.eye(len(phi)))
        self.d = self.db.solve()

    def zero_shot(self, phi):
        mu0 = self.mu / np.mean(list(self.rhos.values()))
        s = lasso_cd(self.d.T @ self.d, self.d.T @ phi, mu0)
        return self.l @ s


def stream(rng, tasks, passes, d, dm):
    """(task, alpha, Gamma, phi): Gamma = 100 (M M'/d + I/2) (a PG Hessian's scale:
    the cost times 1/sigma^2), each task `passes` times."""
    data = {}
    for t in range(tasks):
        m = rng.standard_normal((d, d))
        gamma = 100.0 * (m @ m.T / d + 0.5 * np.eye(d))
        data[t] = (rng.standard_normal(d), gamma, rng.uniform(0, 1, dm))
    order = [t for _ in range(passes) for t in rng.permutation(tasks)]
    return [(t, *data[t]) for t in order]


def median_seconds(call, items):
    times = []
    for item in items:
        start = time.perf_counter()
        call(item)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def relative_error(a, b):
    return float(np.max(np.abs(np.asarray(a) - np.asarray(b))) / max(1.0, np.max(np.abs(b))))


def bench(name, d, k, dm, mu, tasks, passes, seed):
    rng = np.random.default_rng(seed)
    items = stream(rng, tasks, passes, d, dm)
    tests = [rng.uniform(0, 1, dm) for _ in range(20)]
    module = tadell.TaDeLL(d, dm, seed=seed, k=k, mu=mu)
    plain = NumpyTaDeLL(module.L, module.D, mu, module.options["lambda"])
    t_module = median_seconds(lambda it: module.update(*it), items)
    t_numpy = median_seconds(lambda it: plain.update(*it), items)
    err = max(relative_error(module.L, plain.l), relative_error(module.D, plain.d),
              max(relative_error(module.codes[t], plain.codes[t]) for t in plain.codes))
    z_module = median_seconds(module.zero_shot, tests)
    z_numpy = median_seconds(plain.zero_shot, tests)
    err = max(err, max(relative_error(module.zero_shot(p), plain.zero_shot(p)) for p in tests))
    if err > 1e-9:
        raise SystemExit(f"{name}: the implementations disagree (relative error {err:.2e})")
    return t_module, t_numpy, z_module, z_numpy, err


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", type=int, default=20)
    parser.add_argument("--passes", type=int, default=3)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    # (name, d, k, dm, mu): configs/<domain>.yaml's tadell settings, then k = 10, d = 50.
    sizes = [("sm", 2, 1, 3, 0.1), ("cartpole", 4, 5, 4, 1.0), ("bicycle", 4, 1, 6, 1.0),
             ("quadrotor", 18, 5, 4, 1.0), ("k=10, d=50", 50, 10, 10, 1.0)]
    print(f"{'size':<12} {'d':>3} {'k':>3} {'dm':>3} {'update: module':>15} {'numpy':>10} "
          f"{'ratio':>7} {'zero-shot: module':>18} {'numpy':>10} {'ratio':>7} {'max rel err':>12}")
    for name, d, k, dm, mu in sizes:
        tm, tn, zm, zn, err = bench(name, d, k, dm, mu, args.tasks, args.passes, args.seed)
        print(f"{name:<12} {d:3d} {k:3d} {dm:3d} {tm * 1e6:13.1f}us {tn * 1e6:8.1f}us "
              f"{tn / tm:6.1f}x {zm * 1e6:16.1f}us {zn * 1e6:8.1f}us {zn / zm:6.1f}x {err:12.1e}")
    learner = tadell.TaDeLL(2, 3, seed=1, k=1)
    learner.update(0, np.ones(2), np.eye(2), np.ones(3))
    overhead = median_seconds(lambda _: learner._impl.theta(0), range(20000))
    bare = median_seconds(lambda _: tadell.learner_seed(1, 0, "tadell"), range(20000))
    print(f"call overhead: learner.theta(0) {overhead * 1e6:.2f}us, "
          f"tadell.learner_seed(...) {bare * 1e6:.2f}us (median of 20000 calls)")


if __name__ == "__main__":
    main()
