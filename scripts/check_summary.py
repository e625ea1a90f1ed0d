#!/usr/bin/env python3
"""Re-computation of summary.json of a tadell run from its long-format files.

From curves.csv, zero_shot.csv and studies.csv of RESULTS_DIR (each also
read from X.csv.gz), with its own copy of the random streams (xoshiro256**,
SplitMix64, Rng::ForStream, StreamLabel and UniformInt of lib/core/rng.h)
and of the rules of lib/results/statistics.h, lib/results/summary.h and lib/rl/studies.h,
it recomputes:
  * per phase, method and iteration: the across-trial mean and standard
    error (ddof = 1) of the per-trial task-mean reward (to 1e-12 relative)
    and the 95% percentile-bootstrap interval (the same draws: bit-identical
    or to 1e-12); the cells `first`, `last` and `auc` (per trial, the mean
    over iterations of the task-mean reward; its interval, from the stream
    labelled "auc", bit-identical), each with its per-trial `values` (in
    trial order, the same count, each to 1e-12);
  * per zero-shot method: the same cells for the per-trial mean reward and
    jumpstart;
  * per study, variant and method: mean, se, n and `values` of the reward
    and jumpstart (studies hold no interval);
  * rliable's aggregates (statistics.h, results.h) over the per-(trial,
    task) scores (a curve's per-task mean reward over its iterations; a
    zero-shot reward): `iqm`, `median` and `n_scores` of every auc and
    zero-shot reward cell and the trial-bootstrap `iqm_ci` (the same draws,
    bit-identical), each zero-shot method's `unstable_fraction` from
    zero_shot.csv's spectral_radius, and the list `probability_of_improvement`
    entry by entry and in order (every ordered pair of a phase's methods with
    curves of one length, then of the zero-shot methods): a, b, direction,
    pairs, wins, ties, losses and p exactly, its interval bit-identical;
  * the three lists of paired tests, entry by entry and in order, with
    exactly the expected entries: `comparisons` (methods of a phase; zero-shot
    methods), `zero_shot_vs_trained` (each zero-shot method's reward against
    the warm-start pg curve's last iteration) and `study_comparisons` (every
    two variants of a study and method; also its `study` and `method`). Per
    entry: phase, statistic, iteration, a, b, n, wins, losses (exactly),
    mean, se, t (1e-12), the sign-flip p-value (exactly: the same
    enumeration or the same Monte Carlo draws), and the Student-t p-value
    against the closed form of Abramowitz & Stegun 26.7.3-4 for integer df
    (1e-9 absolute), an independent route to the C++ continued fraction.
It expects every field this tadell writes (results.h, studies.h); a
summary.json without one of them (written by an older tadell) fails with
exit 1, naming the first missing field.
It is the independent check of the C++ statistics, so it shares no code with
scripts/tadell_results (which plot.py and claims.py use): its own CSV
reading and its own statistics are the point.
Pure Python 3 standard library. Exits non-zero on any mismatch.

usage: check_summary.py RESULTS_DIR
"""
import csv
import gzip
import io
import json
import math
import os
import sys

MASK = (1 << 64) - 1
GOLDEN = 0x9E3779B97F4A7C15

# --- lib/core/rng.h ---------------------------------------------------------


def splitmix64_mix(state):
    """SplitMix64 of `state` already advanced by GOLDEN: the output."""
    z = state
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
    return z ^ (z >> 31)


def stream_label(label):
    """FNV-1a of the label's bytes."""
    h = 0xCBF29CE484222325
    for c in label.encode():
        h ^= c
        h = (h * 0x100000001B3) & MASK
    return h


class Rng:
    def __init__(self, seed):
        s = seed & MASK
        self.s = []
        for _ in range(4):
            s = (s + GOLDEN) & MASK
            self.s.append(splitmix64_mix(s))

    @staticmethod
    def for_stream(root, path):
        h = (root ^ 0x6A09E667F3BCC909) & MASK
        h = splitmix64_mix((h + GOLDEN) & MASK)
        for p in path:
            tmp = h ^ ((p + GOLDEN + ((h << 6) & MASK) + (h >> 2)) & MASK)
            h = splitmix64_mix((tmp + GOLDEN) & MASK)
        return Rng(h)

    def next_u64(self):
        s0, s1, s2, s3 = self.s
        x = (s1 * 5) & MASK
        result = ((((x << 7) | (x >> 57)) & MASK) * 9) & MASK
        t = (s1 << 17) & MASK
        s2 ^= s0
        s3 ^= s1
        s1 ^= s2
        s0 ^= s3
        s2 ^= t
        s3 = ((s3 << 45) | (s3 >> 19)) & MASK
        self.s = [s0, s1, s2, s3]
        return result

    def uniform_int(self, n):
        limit = MASK - MASK % n
        x = self.next_u64()
        while x >= limit:
            x = self.next_u64()
        return x % n


# --- lib/results/statistics.h -------------------------------------------


def fsum_seq(xs):
    """Left-to-right sum from 0.0, as the C++ does (not sum(): Python 3.12's
    sum() of floats is compensated)."""
    s = 0.0
    for x in xs:
        s += x
    return s


def mean_se(v):
    n = len(v)
    if n == 0:
        return math.nan, math.nan
    mean = fsum_seq(v) / n
    if n < 2:
        return mean, math.nan
    ss = fsum_seq((x - mean) * (x - mean) for x in v)
    return mean, math.sqrt(ss / (n - 1)) / math.sqrt(n)


def bootstrap(v, rng, resamples, level):
    if len(v) < 2 or not all(math.isfinite(x) for x in v):
        return math.nan, math.nan
    n = len(v)
    means = []
    draw = rng.uniform_int
    for _ in range(resamples):
        s = 0.0
        for _ in range(n):
            s += v[draw(n)]
        means.append(s / n)
    means.sort()
    k = math.floor(float(resamples - 1) * (1.0 - level) / 2.0 + 1e-9)
    return means[k], means[resamples - 1 - k]


def iqm(v):
    """scipy.stats.trim_mean(v, 0.25), summed in ascending order from 0.0."""
    if not v or any(math.isnan(x) for x in v):
        return math.nan
    s = sorted(v)
    cut = len(s) // 4  # int(0.25 n)
    return fsum_seq(s[cut:len(s) - cut]) / (len(s) - 2 * cut)


def median(v):
    if not v or any(math.isnan(x) for x in v):
        return math.nan
    s = sorted(v)
    h = len(s) // 2
    return s[h] if len(s) % 2 else 0.5 * (s[h - 1] + s[h])


def percentile(stats, level):
    stats.sort()
    k = math.floor(float(len(stats) - 1) * (1.0 - level) / 2.0 + 1e-9)
    return stats[k], stats[len(stats) - 1 - k]


def bootstrap_iqm(clusters, rng, resamples, level):
    """Trials (clusters of scores) resampled with replacement, each with all
    its scores; the IQM of each pooled resample."""
    if len(clusters) < 2 or any(math.isnan(x) for c in clusters for x in c):
        return math.nan, math.nan
    n = len(clusters)
    stats = []
    for _ in range(resamples):
        pool = []
        for _ in range(n):
            pool.extend(clusters[rng.uniform_int(n)])
        stats.append(iqm(pool))
    return percentile(stats, level)


def improvement(x, y, rng, resamples, level):
    """P(X > Y) of paired per-trial score lists x[r], y[r] (trials with pairs
    only): (2 wins + ties) / (2 pairs), and its trial-bootstrap interval from
    the integers s_r = 2 wins_r + ties_r and n_r."""
    out = {"pairs": 0, "wins": 0, "ties": 0, "losses": 0, "p": math.nan, "ci": (math.nan, math.nan)}
    s, n, nan = [], [], False
    for xr, yr in zip(x, y):
        if not xr:
            continue
        w = sum(1 for a, b in zip(xr, yr) if a > b)
        t = sum(1 for a, b in zip(xr, yr) if a == b)
        nan = nan or any(math.isnan(a) or math.isnan(b) for a, b in zip(xr, yr))
        out["wins"] += w
        out["ties"] += t
        out["losses"] += sum(1 for a, b in zip(xr, yr) if a < b)
        out["pairs"] += len(xr)
        s.append(2 * w + t)
        n.append(len(xr))
    if nan or out["pairs"] == 0:
        return out
    out["p"] = (2 * out["wins"] + out["ties"]) / (2 * out["pairs"])
    if len(s) < 2:
        return out
    stats = []
    for _ in range(resamples):
        ss = nn = 0
        for _ in range(len(s)):
            r = rng.uniform_int(len(s))
            ss += s[r]
            nn += n[r]
        stats.append(ss / (2 * nn))
    out["ci"] = percentile(stats, level)
    return out


SIGN_FLIP_EXACT_MAX_N = 20
SIGN_FLIP_SAMPLES = 10000
SIGN_FLIP_TOL = 1e-12


def half_sums(d):
    out = []
    for pattern in range(1 << len(d)):
        s = 0.0
        for i, x in enumerate(d):
            s += -x if (pattern >> i) & 1 else x
        out.append(s)
    return out


def first_index(xs, pred):
    """Smallest i with pred(xs[i]) true (pred false then true along xs)."""
    lo, hi = 0, len(xs)
    while lo < hi:
        mid = (lo + hi) // 2
        if pred(xs[mid]):
            hi = mid
        else:
            lo = mid + 1
    return lo


def sign_flip_exact(d, thr):
    n = len(d)
    h = n // 2
    left = half_sums(d[:h])
    right = sorted(half_sums(d[h:]))
    count = 0
    for a in left:
        count += len(right) - first_index(right, lambda b: (a + b) / n >= thr)
        count += first_index(right, lambda b: (a + b) / n > -thr)
    return count


def sign_flip_brute(d, thr):
    """All 2^n patterns summed directly (a cross-check for small n)."""
    n = len(d)
    return sum(1 for s in half_sums(d) if abs(s / n) >= thr)


def sign_flip_monte_carlo(d, thr, rng):
    n = len(d)
    words = (n + 63) // 64
    count = 0
    for _ in range(SIGN_FLIP_SAMPLES):
        w = [rng.next_u64() for _ in range(words)]
        s = 0.0
        for i, x in enumerate(d):
            s += -x if (w[i // 64] >> (i % 64)) & 1 else x
        if abs(s / n) >= thr:
            count += 1
    return count


def student_t_two_sided(t, df):
    """P(|T| >= |t|) = 1 - A(t|df), A from Abramowitz & Stegun 26.7.3 (odd df)
    and 26.7.4 (even df)."""
    th = math.atan(abs(t) / math.sqrt(df))
    c2 = math.cos(th) ** 2
    if df % 2 == 1:
        a = th
        if df > 1:
            term, acc = 1.0, 1.0
            for j in range(1, (df - 3) // 2 + 1):
                term *= c2 * (2 * j) / (2 * j + 1)
                acc += term
            a += math.sin(th) * math.cos(th) * acc
        a *= 2 / math.pi
    else:
        term, acc = 1.0, 1.0
        for j in range(1, (df - 2) // 2 + 1):
            term *= c2 * (2 * j - 1) / (2 * j)
            acc += term
        a = math.sin(th) * acc
    return 1.0 - a


def paired(a, b, rng):
    d = [x - y for x, y in zip(a, b)]
    n = len(d)
    mean, se = mean_se(d)
    out = {"n": n, "mean": mean, "se": se, "t": math.nan, "t_p": math.nan,
           "wins": sum(1 for x in d if x > 0), "losses": sum(1 for x in d if x < 0),
           "sign_flip_p": math.nan, "sign_flip": "exact", "sign_flip_patterns": 0}
    if math.isfinite(se) and se > 0:
        out["t"] = mean / se
        out["t_p"] = student_t_two_sided(out["t"], n - 1)
    if n == 0 or not math.isfinite(mean):
        return out
    thr = abs(mean) - SIGN_FLIP_TOL
    if n <= SIGN_FLIP_EXACT_MAX_N:
        total = 1 << n
        count = total if thr <= 0 else sign_flip_exact(d, thr)
        if n <= 10 and thr > 0 and count != sign_flip_brute(d, thr):
            raise AssertionError("sign-flip half-sum count differs from the brute force")
        out["sign_flip_p"] = count / total
        out["sign_flip_patterns"] = total
    else:
        count = SIGN_FLIP_SAMPLES if thr <= 0 else sign_flip_monte_carlo(d, thr, rng)
        out["sign_flip_p"] = (1 + count) / (SIGN_FLIP_SAMPLES + 1)
        out["sign_flip"] = "monte_carlo"
        out["sign_flip_patterns"] = SIGN_FLIP_SAMPLES
    return out


# --- the check --------------------------------------------------------------


class Checker:
    def __init__(self):
        self.errors = []
        self.numbers = 0
        self.bounds = 0
        self.bounds_identical = 0
        self.values = 0
        self.values_identical = 0

    def fail(self, where, msg):
        self.errors.append(f"{where}: {msg}")

    def close(self, where, got, want, rel=1e-12, absolute=0.0):
        """got from summary.json (None = null), want recomputed."""
        self.numbers += 1
        if got is None or want is None or not math.isfinite(want):
            if not (got is None and (want is None or not math.isfinite(want))):
                self.fail(where, f"summary.json has {got}, recomputed {want}")
            return
        if got == want:
            return
        if abs(got - want) > max(rel * max(abs(got), abs(want)), absolute):
            self.fail(where, f"summary.json has {got!r}, recomputed {want!r}")

    def bound(self, where, got, want, identical=False):
        """An interval bound: to 1e-12, or with `identical` bit for bit."""
        self.bounds += 1
        if got is not None and got == want:
            self.bounds_identical += 1
        if identical:
            self.equal(where, got, want if want is not None and math.isfinite(want) else None)
        else:
            self.close(where, got, want)

    def trial_values(self, where, got, want):
        """A cell's per-trial `values` (got, from summary.json) against the
        recomputed ones (want, in trial order): the same count, each to 1e-12."""
        if len(got) != len(want):
            self.fail(where, f"has {len(got)} values, expected {len(want)}")
            return
        for k, (g, w) in enumerate(zip(got, want)):
            self.values += 1
            if g is not None and g == w:
                self.values_identical += 1
            self.close(f"{where}[{k}]", g, w)

    def equal(self, where, got, want):
        self.numbers += 1
        if got != want:
            self.fail(where, f"summary.json has {got!r}, expected {want!r}")


def open_text(path):
    """PATH, or PATH.gz (a committed reproduction keeps large CSVs compressed)."""
    if not os.path.exists(path) and os.path.exists(path + ".gz"):
        return io.TextIOWrapper(gzip.open(path + ".gz"), newline="")
    return open(path, newline="")


def read_curves(path):
    """(phase, method) in order of appearance -> trial -> task -> [rewards]."""
    curves = {}
    with open_text(path) as f:
        for row in csv.DictReader(f):
            key = (row["phase"], row["method"])
            task = curves.setdefault(key, {}).setdefault(int(row["trial"]), {}).setdefault(int(row["task"]), {})
            task[int(row["iteration"])] = float(row["reward"])
    out = {}
    for key, trials in curves.items():
        out[key] = {}
        for r, tasks in trials.items():
            out[key][r] = [[it[i] for i in sorted(it)] for _, it in sorted(tasks.items())]
    return out


def task_mean(tasks, i):
    return fsum_seq(task[i] for task in tasks) / len(tasks)


def per_trial(trials, length, at):
    """Trial -> per-trial statistic: the task-mean at iteration `at`, or the
    mean over iterations of it (at None: "auc")."""
    out = {}
    for r in sorted(trials):
        tasks = trials[r]
        if at is not None:
            out[r] = task_mean(tasks, at)
        else:
            out[r] = fsum_seq(task_mean(tasks, i) for i in range(length)) / length
    return out


def check_cell(ck, where, got, values, rng, resamples, level, with_values=True, identical_ci=False):
    """mean, se, n, the bootstrap interval from `rng` (rng None: the cell has
    none, a study's; identical_ci: bit for bit, else to 1e-12) and,
    with_values, the per-trial `values`."""
    mean, se = mean_se(values)
    ck.close(where + ".mean", got.get("mean"), mean)
    ck.close(where + ".se", got.get("se"), se)
    ck.equal(where + ".n", got.get("n"), len(values))
    if rng is not None:
        lo, hi = bootstrap(values, rng, resamples, level)
        ci = got["ci"]
        ck.bound(where + ".ci[0]", ci[0], lo, identical_ci)
        ck.bound(where + ".ci[1]", ci[1], hi, identical_ci)
    if with_values:
        ck.trial_values(where + ".values", got["values"], values)


def comparison_entry(phase, statistic, iteration, a, b, va, vb, seed):
    trials = [r for r in sorted(va) if r in vb]
    rng = Rng.for_stream(seed, [stream_label("sign_flip"), stream_label(phase), stream_label(statistic),
                                stream_label(a), stream_label(b)])
    e = paired([va[r] for r in trials], [vb[r] for r in trials], rng)
    e.update({"phase": phase, "statistic": statistic, "iteration": iteration, "a": a, "b": b})
    return e


COMPARISON_KEYS = ("phase", "statistic", "iteration", "a", "b", "n", "wins", "losses", "sign_flip",
                   "sign_flip_patterns")


def check_comparisons(ck, name, got_list, expected, extra_keys=()):
    """summary.json's list NAME against the expected entries, one by one and
    in order; returns the number of exact sign-flip tests expected."""
    if len(got_list) != len(expected):
        ck.fail(name, f"{len(got_list)} entries, expected {len(expected)}")
    for k, (got, want) in enumerate(zip(got_list, expected)):
        where = f"{name}[{k}] ({want['phase']} {want['statistic']} {want['a']} - {want['b']})"
        for key in COMPARISON_KEYS + tuple(extra_keys):
            ck.equal(f"{where}.{key}", got.get(key), want[key])
        for key in ("mean", "se", "t"):
            ck.close(f"{where}.{key}", got.get(key), want[key])
        ck.close(f"{where}.t_p", got.get("t_p"), want["t_p"], rel=0.0, absolute=1e-9)
        ck.equal(f"{where}.sign_flip_p", got.get("sign_flip_p"),
                 None if not math.isfinite(want["sign_flip_p"]) else want["sign_flip_p"])
    return sum(1 for want in expected if want["sign_flip"] == "exact")


def check_aggregates(ck, where, got, scores, rng, resamples, level):
    """The aggregates of a cell over `scores` (trial -> task -> score)."""
    clusters = [[tasks[t] for t in sorted(tasks)] for _, tasks in sorted(scores.items()) if tasks]
    pool = [x for c in clusters for x in c]
    ck.equal(where + ".n_scores", got["n_scores"], len(pool))
    ck.close(where + ".iqm", got["iqm"], iqm(pool))
    ck.close(where + ".median", got["median"], median(pool))
    lo, hi = bootstrap_iqm(clusters, rng, resamples, level)
    ci = got["iqm_ci"]
    ck.bound(where + ".iqm_ci[0]", ci[0], lo, identical=True)
    ck.bound(where + ".iqm_ci[1]", ci[1], hi, identical=True)


def curve_task_scores(trials, length):
    """trial -> task -> the task's mean reward over iterations 0..length-1."""
    return {r: {t: fsum_seq(task[i] for i in range(length)) / length for t, task in enumerate(tasks)}
            for r, tasks in trials.items()}


def improvement_entries(phase, score, methods, scores, comparable, seed, resamples, level):
    """The expected probability_of_improvement entries of a phase."""
    out = []
    for i, a in enumerate(methods):
        for j, b in enumerate(methods):
            if i == j or not comparable(a, b):
                continue
            x, y = [], []
            for r in sorted(scores[a]):
                if r not in scores[b]:
                    continue
                tasks = [t for t in sorted(scores[a][r]) if t in scores[b][r]]
                x.append([scores[a][r][t] for t in tasks])
                y.append([scores[b][r][t] for t in tasks])
            first, second = methods[min(i, j)], methods[max(i, j)]
            rng = Rng.for_stream(seed, [stream_label("improvement"), stream_label(phase), stream_label(first),
                                        stream_label(second)])
            e = improvement(x, y, rng, resamples, level)
            e.update({"phase": phase, "score": score, "a": a, "b": b, "direction": f"{a} > {b}"})
            out.append(e)
    return out


def check_improvements(ck, got_list, expected):
    name = "probability_of_improvement"
    if len(got_list) != len(expected):
        ck.fail(name, f"{len(got_list)} entries, expected {len(expected)}")
    for k, (got, want) in enumerate(zip(got_list, expected)):
        where = f"{name}[{k}] ({want['phase']} {want['direction']})"
        for key in ("phase", "score", "a", "b", "direction", "pairs", "wins", "ties", "losses"):
            ck.equal(f"{where}.{key}", got.get(key), want[key])
        ck.equal(f"{where}.p", got.get("p"), None if not math.isfinite(want["p"]) else want["p"])
        ci = got["ci"]
        ck.bound(f"{where}.ci[0]", ci[0], want["ci"][0], identical=True)
        ck.bound(f"{where}.ci[1]", ci[1], want["ci"][1], identical=True)


def read_studies(d):
    """studies.csv[.gz] of D, None when absent: (study, method) in first-seen
    order -> variants in first-seen order, and (study, variant, method) ->
    trial -> [sum of reward, sum of jumpstart, rows], summed in row order."""
    path = os.path.join(d, "studies.csv")
    if not os.path.exists(path) and not os.path.exists(path + ".gz"):
        return None
    groups, acc = {}, {}
    with open_text(path) as f:
        for row in csv.DictReader(f):
            vs = groups.setdefault((row["study"], row["method"]), [])
            if row["variant"] not in vs:
                vs.append(row["variant"])
            a = acc.setdefault((row["study"], row["variant"], row["method"]), {}).setdefault(
                int(row["trial"]), [0.0, 0.0, 0])
            a[0] += float(row["reward"])
            a[1] += float(row["jumpstart"])
            a[2] += 1
    return groups, acc


def main():
    import argparse
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("results_dir", help="a tadell run directory (holding summary.json)")
    d = ap.parse_args().results_dir
    if not os.path.isdir(d):
        print("check_summary.py: %s: no such directory" % d, file=sys.stderr)
        return 2
    if not os.path.isfile(os.path.join(d, "summary.json")):
        print("check_summary.py: %s holds no summary.json (not a finished tadell run)" % d, file=sys.stderr)
        return 2
    summary = json.load(open(os.path.join(d, "summary.json")))
    ck = Checker()
    boot = summary["bootstrap"]
    resamples, level, seed = boot["resamples"], boot["level"], boot["seed"]
    if os.path.exists(os.path.join(d, "meta.json")):
        meta_seed = json.load(open(os.path.join(d, "meta.json"))).get("seed")
        ck.equal("bootstrap.seed (against meta.json)", seed, meta_seed)

    # Curves.
    curves = read_curves(os.path.join(d, "curves.csv"))
    phases = summary["phases"]
    cells = 0
    aggregate_cells = 0
    order = {}  # phase -> methods in order of appearance
    lengths = {}
    for (phase, method), trials in curves.items():
        order.setdefault(phase, []).append(method)
        where = f"phases.{phase}.{method}"
        entry = phases.get(phase, {}).get(method)
        if entry is None:
            ck.fail(where, "missing from summary.json")
            continue
        length = max(len(task) for tasks in trials.values() for task in tasks)
        lengths[(phase, method)] = length
        ck.equal(where + ".iterations", entry.get("iterations"), length - 1)
        curve = entry["curve"]
        bad = [key for key in ("mean", "se", "ci_lo", "ci_hi") if len(curve[key]) != length]
        for key in bad:
            ck.fail(f"{where}.curve.{key}", f"has {len(curve[key])} values, expected {length}")
        if bad:
            continue
        for i in range(length):
            values = [task_mean(trials[r], i) for r in sorted(trials)]
            rng = Rng.for_stream(seed, [stream_label("bootstrap"), stream_label(phase), stream_label(method), i])
            cell = {"mean": curve["mean"][i], "se": curve["se"][i], "n": len(values),
                    "ci": [curve["ci_lo"][i], curve["ci_hi"][i]]}
            check_cell(ck, f"{where}.curve[{i}]", cell, values, rng, resamples, level, with_values=False)
            cells += 1
            for name, at in (("first", 0), ("last", length - 1)):
                if i == at:
                    rng = Rng.for_stream(seed, [stream_label("bootstrap"), stream_label(phase),
                                                stream_label(method), i])
                    check_cell(ck, f"{where}.{name}", entry[name], values, rng, resamples, level)
        auc = per_trial(trials, length, None)
        rng = Rng.for_stream(seed, [stream_label("bootstrap"), stream_label(phase), stream_label(method),
                                    stream_label("auc")])
        check_cell(ck, where + ".auc", entry["auc"], [auc[r] for r in sorted(auc)], rng, resamples, level,
                   identical_ci=True)
        rng = Rng.for_stream(seed, [stream_label("iqm"), stream_label(phase), stream_label(method)])
        check_aggregates(ck, where + ".auc", entry["auc"], curve_task_scores(trials, length), rng,
                         resamples, level)
        aggregate_cells += 1
    for phase, methods in phases.items():
        for method in methods:
            if (phase, method) not in curves:
                ck.fail(f"phases.{phase}.{method}", "not in curves.csv")

    # Zero-shot.
    expected = []
    for phase, methods in order.items():
        for i, a in enumerate(methods):
            for b in methods[i + 1:]:
                length = lengths.get((phase, a))
                if length is None or lengths.get((phase, b)) != length:
                    continue
                for statistic, at in (("first", 0), ("last", length - 1), ("auc", None)):
                    expected.append(comparison_entry(phase, statistic, at, a, b,
                                                     per_trial(curves[(phase, a)], length, at),
                                                     per_trial(curves[(phase, b)], length, at), seed))
    zs_path = os.path.join(d, "zero_shot.csv")
    zs_cells = 0
    zorder, reward = [], {}
    zscores, radii = {}, {}  # method -> trial -> task -> reward; method -> spectral radii
    if os.path.exists(zs_path) or os.path.exists(zs_path + ".gz"):
        acc = {}
        with open_text(zs_path) as f:
            for row in csv.DictReader(f):
                m = row["method"]
                if m not in acc:
                    zorder.append(m)
                    acc[m] = {}
                    zscores[m] = {}
                    radii[m] = []
                a = acc[m].setdefault(int(row["trial"]), [0.0, 0.0, 0])
                a[0] += float(row["reward"])
                a[1] += float(row["jumpstart"])
                a[2] += 1
                zscores[m].setdefault(int(row["trial"]), {})[int(row["task"])] = float(row["reward"])
                radii[m].append(float(row["spectral_radius"]))
        reward = {m: {r: a[0] / a[2] for r, a in acc[m].items()} for m in zorder}
        jump = {m: {r: a[1] / a[2] for r, a in acc[m].items()} for m in zorder}
        zs = summary["zero_shot"]
        for m in zorder:
            if m not in zs:
                ck.fail(f"zero_shot.{m}", "missing from summary.json")
                continue
            for stat, per in (("reward", reward), ("jumpstart", jump)):
                where = f"zero_shot.{m}.{stat}"
                rng = Rng.for_stream(seed, [stream_label("bootstrap"), stream_label("zero_shot"),
                                            stream_label(m), stream_label(stat)])
                check_cell(ck, where, zs[m][stat], [per[m][r] for r in sorted(per[m])], rng, resamples, level)
                zs_cells += 1
            rng = Rng.for_stream(seed, [stream_label("iqm"), stream_label("zero_shot"), stream_label(m)])
            check_aggregates(ck, f"zero_shot.{m}.reward", zs[m]["reward"], zscores[m], rng, resamples, level)
            aggregate_cells += 1
            unstable = sum(1 for x in radii[m] if x >= 1.0)
            ck.equal(f"zero_shot.{m}.unstable_fraction", zs[m]["unstable_fraction"], unstable / len(radii[m]))
        for m in zs:
            if m not in acc:
                ck.fail(f"zero_shot.{m}", "not in zero_shot.csv")
        for i, a in enumerate(zorder):
            for b in zorder[i + 1:]:
                expected.append(comparison_entry("zero_shot", "reward", None, a, b, reward[a], reward[b], seed))

    # rliable's probability of improvement: the ordered pairs of a phase's
    # methods with curves of one length, then of the zero-shot methods.
    improvements = []
    for phase, methods in order.items():
        scores = {m: curve_task_scores(curves[(phase, m)], lengths[(phase, m)]) for m in methods
                  if (phase, m) in lengths}
        improvements += improvement_entries(
            phase, "auc", [m for m in methods if m in scores], scores,
            lambda a, b, phase=phase: lengths[(phase, a)] == lengths[(phase, b)], seed, resamples, level)
    if zorder:
        improvements += improvement_entries("zero_shot", "reward", zorder, zscores, lambda a, b: True, seed,
                                            resamples, level)
    check_improvements(ck, summary["probability_of_improvement"], improvements)

    # Paired tests: between methods of a phase and zero-shot methods; each
    # zero-shot method against the warm-start pg curve's last iteration (PG
    # trained on the test tasks); between the variants of a study.
    exact_p = check_comparisons(ck, "comparisons", summary["comparisons"], expected)
    trained = []
    pg = ("warm_start", "pg")
    if pg in lengths:
        at = lengths[pg] - 1
        last = per_trial(curves[pg], lengths[pg], at)
        trained = [comparison_entry("zero_shot_vs_trained", "reward-last", at, m, "pg", reward[m], last, seed)
                   for m in zorder]
    exact_p += check_comparisons(ck, "zero_shot_vs_trained", summary["zero_shot_vs_trained"], trained)

    studies = read_studies(d)
    study_cells = 0
    study_pairs = []
    if studies is None or not studies[1]:
        for key in ("studies", "study_comparisons"):
            if key in summary:
                ck.fail(key, "in summary.json, but studies.csv has no rows")
    else:
        groups, sacc = studies
        got_studies = summary["studies"]
        for (study, variant, method), by_trial in sacc.items():
            for stat, k in (("reward", 0), ("jumpstart", 1)):
                where = f"studies.{study}.{variant}.{method}.{stat}"
                got = got_studies.get(study, {}).get(variant, {}).get(method, {}).get(stat)
                if got is None:
                    ck.fail(where, "missing")
                    continue
                check_cell(ck, where, got, [a[k] / a[2] for _, a in sorted(by_trial.items())], None,
                           resamples, level)
                study_cells += 1
        for study, variants in got_studies.items():
            for variant, methods in variants.items():
                for method in methods:
                    if (study, variant, method) not in sacc:
                        ck.fail(f"studies.{study}.{variant}.{method}", "not in studies.csv")
        for (study, method), vs in groups.items():
            means = {v: {r: a[0] / a[2] for r, a in sacc[(study, v, method)].items()} for v in vs}
            for i, a in enumerate(vs):
                for b in vs[i + 1:]:
                    e = comparison_entry(study + "/" + method, "reward", None, a, b, means[a], means[b], seed)
                    e.update({"study": study, "method": method})
                    study_pairs.append(e)
        exact_p += check_comparisons(ck, "study_comparisons", summary["study_comparisons"], study_pairs,
                                     extra_keys=("study", "method"))
    n_tests = len(expected) + len(trained) + len(study_pairs)

    print(f"check_summary: {d}/summary.json against curves.csv" +
          (", zero_shot.csv" if zs_cells else "") + (", studies.csv" if study_cells else "") +
          f" (bootstrap B = {resamples}, level {level}, seed {seed})")
    print(f"  curves: {len(curves)} phase/method cells, {cells} iterations: mean, se and n; first, last and auc")
    print(f"  zero-shot: {zs_cells} method/statistic cells; studies: {study_cells} variant/method/statistic cells")
    print(f"  rliable: {aggregate_cells} cells' iqm, iqm_ci, median and n_scores; {len(improvements)} "
          "probability_of_improvement entries; the zero-shot unstable_fraction")
    print(f"  bootstrap bounds: {ck.bounds} checked, {ck.bounds_identical} bit-identical "
          f"({ck.bounds - ck.bounds_identical} null or within 1e-12)")
    print(f"  per-trial values: {ck.values} checked, {ck.values_identical} bit-identical")
    print(f"  paired tests: {len(expected)} comparisons, {len(trained)} zero_shot_vs_trained, "
          f"{len(study_pairs)} study_comparisons ({exact_p} exact sign-flip, {n_tests - exact_p} Monte Carlo); "
          "Student-t p against A&S 26.7.3-4")
    print(f"  {ck.numbers} values compared")
    if ck.errors:
        print(f"FAILED: {len(ck.errors)} mismatches", file=sys.stderr)
        for e in ck.errors[:30]:
            print("  " + e, file=sys.stderr)
        if len(ck.errors) > 30:
            print(f"  ... and {len(ck.errors) - 30} more", file=sys.stderr)
        return 1
    print("OK")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except (OSError, ValueError) as e:  # unreadable or malformed files: one line, no traceback
        sys.exit("check_summary.py: %s" % e)
    except KeyError as e:  # a field every summary.json (and CSV) of this tadell has
        sys.exit("check_summary.py: no field %s in summary.json or a CSV (written by an older tadell? "
                 "rerun the run with this one)" % e)
