#!/usr/bin/env python3
"""Check `tadell simulate` against the independent reference domains_ref.py.

Usage: check_simulate.py TADELL_BINARY

Runs `tadell simulate` on several random tasks of each of the four domains
(`sm`, `cartpole`, `bicycle`, `quadrotor`; docs/method.md, section 2) with
deterministic policies (`--theta`, `--sigma 0`) and with action files
(`--actions`), including trajectories that fail partway and on the first step
(and, for the quadrotor, actions beyond what hovering rotors can deliver, so
that the clip of W_i^2 at 0 is exercised), and compares every number of the
CSV with the reference to 1e-9 (absolute + relative). With `--sigma > 0` the
noise cannot be reproduced here, so the states and rewards are checked against
the reference driven by the actions tadell printed, and the seed is checked to
be what decides the noise. Also checks that bad task parameters exit with
status 2 and name the parameter. Prints a summary; exits 1 on any mismatch.
"""

import csv
import io
import math
import os
import random
import re
import subprocess
import sys
import tempfile

sys.dont_write_bytecode = True  # keep the source tree clean
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import domains_ref as ref  # noqa: E402

TOL = 1e-9
# Every domain of the reference (domains_ref.DOMAINS), so a new domain is
# checked as soon as it has a reference implementation.
DOMAINS = tuple(ref.DOMAINS)
# A typical action size per domain: the quadrotor's torques act on inertias
# of ~5e-3 kg m^2, so an action of 1 would throw it out within a few steps.
ACTION_SCALE = {"sm": 1.0, "cartpole": 1.0, "bicycle": 0.5, "quadrotor": 0.02}
_missing = [d for d in DOMAINS if d not in ACTION_SCALE]
if _missing:
    sys.exit("check_simulate.py: add a typical action size for %s to ACTION_SCALE" % ", ".join(_missing))


class Checker:
    def __init__(self, binary):
        self.binary = binary
        self.runs = 0
        self.values = 0
        self.max_abs = 0.0
        self.max_rel = 0.0
        self.errors = []
        # (domain, mode) -> {"survived": n, "partway": n, "first step": n}
        self.outcomes = {}

    def error(self, what):
        self.errors.append(what)

    def run(self, args):
        self.runs += 1
        return subprocess.run([self.binary, "simulate"] + args, capture_output=True, text=True)

    def outcome(self, domain, mode, fail_step):
        key = (domain, mode)
        counts = self.outcomes.setdefault(key, {"survived": 0, "partway": 0, "first step": 0})
        counts["survived" if fail_step < 0 else "first step" if fail_step == 0 else "partway"] += 1

    def simulate_csv(self, label, args):
        proc = self.run(args)
        if proc.returncode != 0:
            self.error(f"{label}: exit status {proc.returncode}: {proc.stderr.strip()}")
            return None, None
        rows = list(csv.reader(io.StringIO(proc.stdout)))
        return rows[0], rows[1:]

    def compare(self, label, domain, header, body, expected_rows, check_actions=True):
        spec = ref.DOMAINS[domain]
        want_header = ["t"] + spec["state_names"] + spec["action_names"] + ["reward"]
        if header != want_header:
            self.error(f"{label}: header {header}, expected {want_header}")
            return
        if len(body) != len(expected_rows):
            self.error(f"{label}: {len(body)} rows, expected {len(expected_rows)}")
            return
        ds = len(spec["state_names"])
        da = len(spec["action_names"])
        for h, (got_row, (t, x, a, r)) in enumerate(zip(body, expected_rows)):
            want = [t] + x + a + [r]
            if len(got_row) != len(want):
                self.error(f"{label}: row {h} has {len(got_row)} fields, expected {len(want)}")
                return
            for col, (g, w) in enumerate(zip(got_row, want)):
                if not check_actions and 1 + ds <= col < 1 + ds + da:
                    continue
                self.values += 1
                name = header[col]
                try:
                    gv = float(g)
                except ValueError:
                    self.error(f"{label}: row {h} {name}: '{g}' is not a number")
                    continue
                if math.isnan(w) or math.isnan(gv):
                    if not (math.isnan(w) and math.isnan(gv)):
                        self.error(f"{label}: row {h} {name}: {gv!r}, reference {w!r}")
                    continue
                diff = abs(gv - w)
                self.max_abs = max(self.max_abs, diff)
                if w != 0:
                    self.max_rel = max(self.max_rel, diff / abs(w))
                if diff > TOL + TOL * abs(w):
                    self.error(f"{label}: row {h} {name}: {gv!r}, reference {w!r} (diff {diff:.3g})")


def fmt(values):
    return ",".join(repr(float(v)) for v in values)


def random_task(rng, domain):
    spec = ref.DOMAINS[domain]
    par = {name: rng.uniform(lo, hi) for name, lo, hi in spec["params"]}
    x0 = [rng.uniform(lo, hi) for lo, hi in spec["start_box"]]
    return par, x0


def task_arg(par):
    return ",".join(f"{k}={v!r}" for k, v in par.items())


def check_theta(ch, rng, domain, cases):
    """--theta with --sigma 0: the policy a = Theta x is deterministic."""
    spec = ref.DOMAINS[domain]
    d = len(spec["state_names"]) * len(spec["action_names"])
    for n in range(cases):
        par, x0 = random_task(rng, domain)
        kind = ["lqr", "zero", "gentle", "violent", "lqr-long"][n % 5]
        if kind.startswith("lqr"):
            theta = ref.lqr_theta(domain, par)
        elif kind == "zero":
            theta = [0.0] * d
        elif kind == "gentle":
            theta = [rng.gauss(0, 0.5) for _ in range(d)]
        else:  # positive feedback: sm runs away, the others are thrown off
            theta = [abs(rng.gauss(0, 20)) + 5 for _ in range(d)]
        steps = 150 if kind == "lqr-long" else rng.choice([None, 37, 100])
        action_cost = rng.choice([0.1, 0.1, 1.0, 0.0])
        fail_reward = rng.choice([-10.0, -10.0, -3.25])
        args = [f"--domain={domain}", f"--task={task_arg(par)}", f"--x0={fmt(x0)}", f"--theta={fmt(theta)}",
                "--sigma=0", f"--action-cost={action_cost!r}", f"--fail-reward={fail_reward!r}"]
        if steps is not None:
            args.append(f"--steps={steps}")
        label = f"{domain} theta/{kind} #{n}"
        header, body = ch.simulate_csv(label, args)
        if header is None:
            continue
        expected, fail_step = ref.simulate(domain, par, x0, ref.linear_policy(domain, theta),
                                           100 if steps is None else steps, action_cost, fail_reward)
        ch.outcome(domain, "theta", fail_step)
        ch.compare(label, domain, header, body, expected)


def check_actions(ch, rng, domain, cases, tmp):
    """--actions FILE: the actions come from a file (header and comments allowed)."""
    da = len(ref.DOMAINS[domain]["action_names"])
    scale = ACTION_SCALE[domain]
    kinds = ["random", "ramp", "huge", "random-truncated", "lqr"]
    if domain == "quadrotor":
        kinds.append("clip")
    for n in range(cases):
        par, x0 = random_task(rng, domain)
        kind = kinds[n % len(kinds)]
        rows = 60
        if kind == "lqr":  # the actions of a balancing policy, from the reference
            traj, _ = ref.simulate(domain, par, x0, ref.linear_policy(domain, ref.lqr_theta(domain, par)), rows)
            actions = [a for _, _, a, _ in traj]
        elif kind.startswith("random"):
            actions = [[rng.gauss(0, scale) for _ in range(da)] for _ in range(rows)]
        elif kind == "ramp":  # a first action that grows until the system is thrown out
            sign = 1 if n % 8 < 4 else -1
            actions = [[0.0 if h < 10 else 2.0 * scale * (h - 10) * sign] + [0.0] * (da - 1)
                       for h in range(rows)]
        elif kind == "clip":
            # A yaw torque past what the rotors give at hover (u_yaw > 4 d_t
            # U1 / (4 b_t) = 0.153) clips W1^2 and W3^2 at 0 and makes Wr
            # large; small roll and pitch torques give the gyroscopic term
            # rates to act on. Yaw itself is unbounded.
            yaw = 0.3 if n % 2 else -0.3
            actions = [[rng.gauss(0, scale), rng.gauss(0, scale), yaw] for _ in range(rows)]
        else:
            actions = [[1e6] * da] * rows
        path = os.path.join(tmp, f"{domain}_{n}.csv")
        with open(path, "w") as f:
            f.write("# actions for check_simulate.py\n")
            f.write(",".join(ref.DOMAINS[domain]["action_names"]) + "\n")
            for a in actions:
                f.write(fmt(a) + "\n")
        args = [f"--domain={domain}", f"--task={task_arg(par)}", f"--x0={fmt(x0)}", f"--actions={path}"]
        steps = rows
        if kind == "random-truncated":
            steps = 23
            args.append(f"--steps={steps}")
        label = f"{domain} actions/{kind} #{n}"
        header, body = ch.simulate_csv(label, args)
        if header is None:
            continue
        expected, fail_step = ref.simulate(domain, par, x0, ref.action_list_policy(actions), steps)
        ch.outcome(domain, "actions", fail_step)
        ch.compare(label, domain, header, body, expected)


def check_noisy(ch, rng, domain):
    """--sigma > 0: the dynamics and rewards must follow the printed actions,
    the same seed must repeat the output and another seed must change it."""
    spec = ref.DOMAINS[domain]
    ds = len(spec["state_names"])
    par, x0 = random_task(rng, domain)
    theta = ref.lqr_theta(domain, par)
    base = [f"--domain={domain}", f"--task={task_arg(par)}", f"--x0={fmt(x0)}", f"--theta={fmt(theta)}",
            "--sigma=0.3", "--steps=80"]
    outputs = {}
    for seed in (5, 5, 6):
        proc = ch.run(base + [f"--seed={seed}"])
        if proc.returncode != 0:
            ch.error(f"{domain} noisy seed {seed}: exit status {proc.returncode}: {proc.stderr.strip()}")
            return
        outputs.setdefault(seed, []).append(proc.stdout)
    if outputs[5][0] != outputs[5][1]:
        ch.error(f"{domain} noisy: the same seed gave different output")
    if outputs[5][0] == outputs[6][0]:
        ch.error(f"{domain} noisy: seeds 5 and 6 gave the same output")
    rows = list(csv.reader(io.StringIO(outputs[5][0])))
    header, body = rows[0], rows[1:]
    da = len(spec["action_names"])
    actions = [[float(v) for v in r[1 + ds:1 + ds + da]] for r in body]
    # The noise must be there: the actions are not Theta x (NaN rows, after a
    # failure, do not count).
    deterministic = ref.linear_policy(domain, theta)
    if all(not abs(a[0] - deterministic(0, [float(v) for v in r[1:1 + ds]])[0]) >= 1e-12
           for a, r in zip(actions, body)):
        ch.error(f"{domain} noisy: --sigma 0.3 gave noise-free actions")
    expected, fail_step = ref.simulate(domain, par, x0, ref.action_list_policy(actions), len(body))
    ch.outcome(domain, "noisy", fail_step)
    ch.compare(f"{domain} noisy", domain, header, body, expected, check_actions=False)


def check_bad_input(ch):
    """A missing or unknown task parameter: exit status 2, naming it (names: docs/method.md, section 2)."""
    cases = [
        ("sm", "m=1,d=0.1", "k", "missing"),
        ("sm", "m=1,k=2", "d", "missing"),
        ("cartpole", "m_c=1,l=0.5,d=0.05", "m_p", "missing"),
        ("cartpole", "m_c=1,m_p=0.1,l=0.5,d=0.05,mass=3", "mass", "unknown"),
        ("bicycle", "m=12,a=0.4,h=0.6,b=2,c=0.07", "lambda", "missing"),
        ("bicycle", "m=12,a=0.4,h=0.6,b=2,c=0.07,lambda=70,V=20", "V", "unknown"),
        ("quadrotor", "Ixx=5e-3,Iyy=4.5e-3,l=0.28", "Izz", "missing"),
        # Jr is a constant of the model (docs/method.md, section 2.6), not a task parameter.
        ("quadrotor", "Ixx=5e-3,Iyy=4.5e-3,Izz=1.8e-2,l=0.28,Jr=6.5e-5", "Jr", "unknown"),
    ]
    for domain, task, name, kind in cases:
        ds = len(ref.DOMAINS[domain]["state_names"])
        d = ds * len(ref.DOMAINS[domain]["action_names"])
        proc = ch.run([f"--domain={domain}", f"--task={task}", f"--x0={fmt([0.1] * ds)}",
                       f"--theta={fmt([0.0] * d)}"])
        label = f"{domain} {kind} parameter '{name}'"
        if proc.returncode != 2:
            ch.error(f"{label}: exit status {proc.returncode}, expected 2")
        if not re.search(r"(?<![A-Za-z0-9_])" + re.escape(name) + r"(?![A-Za-z0-9_])", proc.stderr):
            ch.error(f"{label}: stderr does not name it: {proc.stderr.strip()!r}")
        if proc.stdout:
            ch.error(f"{label}: printed a CSV anyway")


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    ch = Checker(sys.argv[1])
    rng = random.Random(20160709)
    with tempfile.TemporaryDirectory() as tmp:
        for domain in DOMAINS:
            check_theta(ch, rng, domain, 15)
            check_actions(ch, rng, domain, 10, tmp)
            check_noisy(ch, rng, domain)
    check_bad_input(ch)

    # The check only means something if it saw both outcomes in each mode.
    for domain in DOMAINS:
        for mode in ("theta", "actions"):
            counts = ch.outcomes.get((domain, mode), {})
            if not counts.get("survived") or not counts.get("partway"):
                ch.error(f"{domain} {mode}: cases did not cover both surviving and failing partway: {counts}")

    print(f"check_simulate: {ch.runs} runs of tadell simulate, {ch.values} values compared, "
          f"max abs error {ch.max_abs:.3g}, max rel error {ch.max_rel:.3g} (tolerance {TOL:g} abs + rel)")
    for (domain, mode), counts in sorted(ch.outcomes.items()):
        print(f"  {domain:9s} {mode:8s} " + ", ".join(f"{k}: {v}" for k, v in counts.items()))
    if ch.errors:
        print(f"FAILED: {len(ch.errors)} mismatch(es)")
        for e in ch.errors[:30]:
            print("  " + e)
        return 1
    print("OK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
