#!/usr/bin/env python3
"""Independent re-computation of the saved models of a tadell run.

For every models/<method>_trial<r>.json of RESULTS_DIR it checks, with its
own linear algebra (pure Python, no numpy needed):
  * L (and D) equal the batch closed form of each task's latest contribution:
    vec(L) = (A/T + lambda I)^-1 (b/T), A = sum_t (s s') kron Gamma,
    b = sum_t vec(Gamma alpha s')  (docs/method.md, Eqs. 3-5; D likewise with phi, rho I),
    judged by the relative residual of those normal equations (the system can
    be ill-conditioned, so the forward difference is printed, not judged);
  * every training task's theta equals L s;
  * every zero-shot code satisfies the LASSO optimality conditions of
    min ||phi - D s||^2 + mu0 ||s||_1 on the final D (mu0 = zero_shot_mu),
    and its theta equals L s; with a zero_shot_guard (clip, shrink) the
    LASSO code is s_unguarded, and s must be the guard of it, recomputed
    here, inside the box of the training codes;
  * the inputs are what the model's recorded settings say (docs/method.md, section 8):
    with gamma_weight "normalized" every Gamma has mean diagonal 1; with
    rho_auto every rho = rho_scale * mean(diag(Gamma)); with a non-zero
    descriptor_constant c every phi (training and test) ends in c.
Exits non-zero on any mismatch.

usage: check_models.py RESULTS_DIR [--tol 1e-9]
"""
import argparse
import glob
import json
import math
import os
import sys


def solve(a, b):
    """Gaussian elimination with partial pivoting; a is n x n (list of rows)."""
    n = len(a)
    m = [row[:] + [b[i]] for i, row in enumerate(a)]
    for col in range(n):
        piv = max(range(col, n), key=lambda r: abs(m[r][col]))
        m[col], m[piv] = m[piv], m[col]
        p = m[col][col]
        for r in range(col + 1, n):
            f = m[r][col] / p
            if f != 0.0:
                row, prow = m[r], m[col]
                for c in range(col, n + 1):
                    row[c] -= f * prow[c]
    x = [0.0] * n
    for r in range(n - 1, -1, -1):
        x[r] = (m[r][n] - sum(m[r][c] * x[c] for c in range(r + 1, n))) / m[r][r]
    return x


def closed_form(triples, rows, k, lam):
    """The batch basis from (s, beta, W) triples, as a rows x k list of rows."""
    n = rows * k
    a = [[0.0] * n for _ in range(n)]
    b = [0.0] * n
    for s, beta, w in triples:
        wb = [sum(w[i][j] * beta[j] for j in range(rows)) for i in range(rows)]
        for ci in range(k):
            for cj in range(k):
                sij = s[ci] * s[cj]
                if sij == 0.0:
                    continue
                for i in range(rows):
                    ai = a[ci * rows + i]
                    for j in range(rows):
                        ai[cj * rows + j] += sij * w[i][j]
            for i in range(rows):
                b[ci * rows + i] += s[ci] * wb[i]
    t = float(len(triples))
    for i in range(n):
        for j in range(n):
            a[i][j] /= t
        a[i][i] += lam
        b[i] /= t
    return a, b


def basis_error(saved, triples, rows, k, lam):
    """Two measures of how far a saved basis is from the batch closed form:
    the relative residual of the normal equations (A/T + lambda I) vec(L) = b/T
    (backward error, independent of the system's conditioning), and the
    relative difference to our own solution of them (forward error)."""
    a, b = closed_form(triples, rows, k, lam)
    vec = [saved[i][c] for c in range(k) for i in range(rows)]  # column-major vec
    n = len(b)
    resid = math.sqrt(sum((sum(a[i][j] * vec[j] for j in range(n)) - b[i]) ** 2 for i in range(n)))
    norm_a = math.sqrt(sum(x * x for row in a for x in row))
    norm_v = math.sqrt(sum(x * x for x in vec))
    norm_b = math.sqrt(sum(x * x for x in b))
    backward = resid / max(norm_a * norm_v + norm_b, 1e-300)
    ours = solve(a, b)
    forward = rel_diff(saved, [[ours[c * rows + i] for c in range(k)] for i in range(rows)])
    return backward, forward


def matvec(m, v):
    return [sum(row[j] * v[j] for j in range(len(v))) for row in m]


def rel_diff(a, b):
    num = math.sqrt(sum((x - y) ** 2 for ra, rb in zip(a, b) for x, y in zip(ra, rb)))
    den = math.sqrt(sum(y * y for rb in b for y in rb))
    return num / max(den, 1e-300)


def vec_diff(a, b):
    return max((abs(x - y) / (1.0 + abs(y)) for x, y in zip(a, b)), default=0.0)


def mean_diag(g):
    return sum(g[i][i] for i in range(len(g))) / len(g)


def settings_problems(m, tol):
    """The saved Gamma, rho and phi against the settings the model records
    (files written before those fields existed are not checked)."""
    problems = []
    for t in m["train"]:
        g = mean_diag(t["gamma"])
        if m.get("gamma_weight") == "normalized" and abs(g - 1.0) > 1e-12:
            problems.append("train task %d: gamma_weight normalized but mean diag Gamma = %r"
                            % (t["task"], g))
        if m.get("rho_auto") and "rho" in t:
            want = m["rho_scale"] * g
            if abs(t["rho"] - want) > tol * abs(want):
                problems.append("train task %d: rho %r != rho_scale * mean diag Gamma = %r"
                                % (t["task"], t["rho"], want))
    c = m.get("descriptor_constant", 0.0)
    if c != 0.0:
        for split in ("train", "test"):
            for t in m.get(split, []):
                if not t["phi"] or t["phi"][-1] != c:
                    problems.append("%s task %d: phi does not end in descriptor_constant %r"
                                    % (split, t["task"], c))
    return problems


def guard_code(s, train_codes, guard):
    """The zero-shot guard (docs/method.md, section 5.4), written again: clip
    to the training codes' box, or shrink toward the nearest training code
    until inside it."""
    lo = [min(c[j] for c in train_codes) for j in range(len(s))]
    hi = [max(c[j] for c in train_codes) for j in range(len(s))]
    if guard == "clip":
        return [min(max(x, a), b) for x, a, b in zip(s, lo, hi)]
    near = min(train_codes, key=lambda c: sum((x - y) ** 2 for x, y in zip(c, s)))
    c = 1.0
    for x, n, a, b in zip(s, near, lo, hi):
        if x > n:
            c = min(c, (b - n) / (x - n))
        elif x < n:
            c = min(c, (a - n) / (x - n))
    c = max(c, 0.0)
    return [min(max(n + c * (x - n), a), b) for x, n, a, b in zip(s, near, lo, hi)]


def check(path, tol):
    m = json.load(open(path))
    problems = []
    l = m["L"]
    d_rows, k = len(l), m["k"]
    triples = [(t["s"], t["alpha"], t["gamma"]) for t in m["train"]]
    backward, forward = basis_error(l, triples, d_rows, k, m["lambda"])
    if backward > tol:
        problems.append("L does not solve the batch closed form: relative residual %.3g "
                        "(relative difference to our solution %.3g)" % (backward, forward))
    for t in m["train"]:
        e = vec_diff(t["theta"], matvec(l, t["s"]))
        if e > tol:
            problems.append("train task %d: theta != L s (%.3g)" % (t["task"], e))
    problems += settings_problems(m, tol)
    if "D" in m:
        dmat = m["D"]
        dm = len(dmat)
        eye = lambda rho: [[rho if i == j else 0.0 for j in range(dm)] for i in range(dm)]
        dtriples = [(t["s"], t["phi"], eye(t["rho"])) for t in m["train"]]
        backward, forward = basis_error(dmat, dtriples, dm, k, m["lambda"])
        if backward > tol:
            problems.append("D does not solve the batch closed form: relative residual %.3g "
                            "(relative difference to our solution %.3g)" % (backward, forward))
    guard = m.get("zero_shot_guard", "none")
    train_codes = [t["s"] for t in m["train"]]
    for t in m.get("test", []):
        s, phi, mu = t["s"], t["phi"], m["zero_shot_mu"]
        if guard != "none":
            want = guard_code(t["s_unguarded"], train_codes, guard)
            e = vec_diff(s, want)
            if e > tol:
                problems.append("test task %d: code != its %s guard (%.3g)" % (t["task"], guard, e))
            s = t["s_unguarded"]
        dmat = m["D"]
        # gradient of ||phi - D s||^2 is 2 D'(D s - phi)
        resid = [x - y for x, y in zip(matvec(dmat, s), phi)]
        grad = [2.0 * sum(dmat[i][c] * resid[i] for i in range(len(dmat))) for c in range(k)]
        scale = 1.0 + mu + max(abs(g) for g in grad)
        for c in range(k):
            if s[c] != 0.0:
                v = abs(grad[c] + mu * math.copysign(1.0, s[c]))
            else:
                v = max(0.0, abs(grad[c]) - mu)
            if v > 1e-6 * scale:
                problems.append("test task %d: zero-shot code violates KKT at %d by %.3g" % (t["task"], c, v))
        e = vec_diff(t["theta"], matvec(l, t["s"]))
        if e > tol:
            problems.append("test task %d: zero-shot theta != L s (%.3g)" % (t["task"], e))
    return problems, len(m["train"]), len(m.get("test", []))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("results_dir")
    ap.add_argument("--tol", type=float, default=1e-9)
    args = ap.parse_args()
    if not os.path.isdir(args.results_dir):
        print("check_models: %s: no such directory" % args.results_dir, file=sys.stderr)
        return 2
    files = sorted(glob.glob(os.path.join(args.results_dir, "models", "*.json")))
    if not files:
        print("check_models: no models/*.json under %s" % args.results_dir, file=sys.stderr)
        return 1
    bad = 0
    files = [f for f in files if "L" in json.load(open(f))]  # skip reports without a basis (sinapov)
    for f in files:
        problems, n_train, n_test = check(f, args.tol)
        status = "ok" if not problems else "FAILED"
        print("%s: %s (%d training tasks, %d test tasks)" % (os.path.basename(f), status, n_train, n_test))
        for p in problems:
            print("  " + p)
        bad += bool(problems)
    print("%d passed, %d failed" % (len(files) - bad, bad))
    return 1 if bad else 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except (OSError, ValueError, KeyError) as e:  # unreadable or malformed models: one line
        sys.exit("check_models: %s" % e)
