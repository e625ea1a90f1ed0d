#!/usr/bin/env python3
"""A fixed-seed fuzzer of tadell's inputs.

Cases, each run under a timeout:
  config    a mutation of a shipped config (a line deleted, duplicated,
            re-indented or replaced by garbage, a key misspelt, a value
            replaced by an extreme or ill-typed one, the file truncated, a
            second document), given to `tadell validate`; mutations of
            configs/smoke.yaml that validate are also run (`tadell run`);
  override  `tadell validate configs/smoke.yaml KEY=VALUE` with keys of the
            config (and misspelt ones) and extreme or ill-typed values; the
            ones that validate are run;
  simulate  a valid `tadell simulate` command of every domain `tadell list`
            names, with one argument mutated, dropped, or an actions file
            that is malformed (a domain without arguments in SIMULATE gets
            a task, start state and policy of its own from a one-trial run
            of configs/smoke.yaml on it);
  sweep     `tadell sweep configs/smoke.yaml ARGS --dry-run` with axes of
            config keys (and bad ones), lists of extreme values, bad
            separators and brackets, tied keys and keys set twice, or a
            malformed --grid file (--sweep-cases of them, from a stream of
            their own, so the cases above are the same with or without);
  report    `tadell report DIR` of a hand-edited copy of the smoke run's
            summary.json (tests/golden/): a number, null or string replaced
            by a value of another type, a count by a fraction or a negative,
            an object or list by a scalar, a required key deleted, or `{}`
            (--report-cases of them, from a stream of their own too).

Every case must exit 0 or 2 (1 only for `run`, an environment failure), and
then:
  * never a signal, a sanitizer report or a timeout (a hang);
  * a rejection (exit 2) is one message naming the config file with its line
    (config), the override (override), the argument or file (simulate), or
    the summary.json and the key path of its malformed value (report),
    never an internal check with a build path; a report case accepted
    (exit 0) is a bad exit: every one of them is malformed;
  * an accepted run writes no nan or inf into a CSV and no null into a
    model's arrays, and a run that fails leaves no summary.json (no partial
    results directory);
  * an accepted simulate prints finite states and rewards (the actions after
    a failure are nan by design, docs/configuration.md).

Then the fixed cases of refusals.py, inputs that must be refused with a
message naming their file, key or flag (a merge into an unfinished run's
directory, a sweep of equal points, a malformed summary.json, ...): one
accepted is "wrongly accepted", and a refused command may change no byte of
the directories it names.

Last the supervised family's cases of supervised_cases.py (its fixed
refusals, --supervised-data-cases generated CSV data sets from the stream of
--seed, and a SIGINT inside a long lifelong stream that must stop within
--sigint-limit seconds), counted as "supervised ...".

It prints the counts (tried / rejected clearly / rejected without a
location / accepted / crash / hang / nan / partial, then the refusals') and
exits 1 if any case broke a rule above ("rejected without a location" is
counted, and fails only with --strict).

usage: fuzz_cli.py TADELL REPO [--cases N] [--sweep-cases N] [--report-cases N] [--seed S]
                   [--timeout SEC] [--strict] [--keep DIR]
"""
import argparse
import csv
import json
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import refusals  # noqa: E402  (beside this file)
import supervised_cases  # noqa: E402

EXTREME = ["0", "-1", "-0.0", "1e308", "-1e308", "1e-320", "1e100", "1e-100", "nan", ".nan", ".inf",
           "-.inf", "2147483648", "-2147483649", "99999999999999999999", "abc", "''", "[]", "{}",
           "[1, 2]", "true", "~", "0x10", "1_000", "\"1\"", "- a", "!!binary aGVsbG8=", "*anchor",
           "&a 1", "[1, nan]", "[0, 0, 1e308, 6]", "{a: 1}"]
# Keys whose large values only mean a long run: in runs they get small or
# ill-typed values, never large ones (a large run is not a hang).
SIZE_KEYS = {"trials", "train", "tune", "test", "horizon", "trajectories", "session_iterations",
             "iterations", "episodes", "k", "pg_iterations", "tasks", "train_tasks"}
SMALL = ["0", "-1", "1", "2", "1.5", "abc", "[]", "{}", "nan", "~", "[0]", "[1, 1]"]
GARBAGE = ["::", "- -", "\t", "key without colon", "[unclosed", "{a: [}", "\x00\x01\x02", "  - x",
           "? complex", "%YAML 9.9", "'''", "a: b: c", "\ufeffname: x", "!!python/object:os.system"]
OVERRIDE_KEYS = ["trials", "seed", "name", "domain.name", "domain.horizon", "tasks.train", "tasks.test",
                 "pg.sigma", "pg.learning_rate", "pg.learner", "pg.theta_init", "pg.trajectories",
                 "tadell.k", "tadell.mu", "tadell.lambda", "pg_ella.k", "sinapov.pg_iterations",
                 "methods", "experiments", "runtime.tasks", "tune.k", "tune.mu", "evaluation.episodes",
                 "warm_start.iterations", "foo.bar", "pg.sigmaa", "tadel.k", "domain", "pg", ".", "",
                 "domain..name", "tasks.train.x", "studies.train_tasks"]
# Valid `tadell simulate` arguments of the domains (the --theta of each has
# action dimension x state dimension entries, action-major). The domains
# fuzzed are the ones `tadell list` prints; one missing here gets its
# arguments from a run (derived_simulate_args).
SIMULATE = {
    "sm": ["--task", "m=1,d=0.1,k=2", "--x0", "1,0", "--theta", "-1,-0.5"],
    "cartpole": ["--task", "m_c=1,m_p=0.15,l=0.5,d=0.05", "--x0", "0,0,0.1,0", "--theta", "1,2,30,6"],
    "bicycle": ["--task", "m=12,a=0.4,h=0.6,b=2,c=0.08,lambda=70", "--x0", "0.1,0",
                "--theta", "-1,-1,-1,-1"],
    "quadrotor": ["--task", "Ixx=5e-3,Iyy=5e-3,Izz=1.8e-2,l=0.28", "--x0", "0.1,0,0,0,0,0",
                  "--theta", ",".join(["-0.1"] * 18)],
}
SIM_OPTIONS = ["--sigma", "--steps", "--seed", "--action-cost", "--fail-reward"]
SIM_VALUES = ["-5", "0", "nan", "inf", "-inf", "1e308", "-1", "abc", "", "1,2", "1e-320", "3.5",
              "18446744073709551616"]
NAN_TOKEN = re.compile(r"(^|,)\s*[-+]?(nan|inf|infinity)\s*(,|$)", re.I)
BUILD_PATH = re.compile(r"[\w/.-]+\.(cc|h|hpp|cpp):\d+")


class Case:
    def __init__(self, kind, args, expect, files=None, run_dir=None, fail_reward=-10.0):
        self.kind, self.args, self.expect = kind, args, expect
        self.files, self.run_dir, self.fail_reward = files or {}, run_dir, fail_reward


def mutate_config(rng, text, for_run):
    lines = text.split("\n")
    body = [i for i, line in enumerate(lines) if line.strip() and not line.lstrip().startswith("#")]
    op = rng.choice(["delete", "duplicate", "indent", "garbage", "key", "value", "value", "value",
                     "truncate", "document"])
    i = rng.choice(body)
    if op == "delete":
        del lines[i]
    elif op == "duplicate":
        lines.insert(i + 1, lines[i])
    elif op == "indent":
        lines[i] = (" " * rng.choice([1, 2, 3, 4])) + lines[i] if rng.random() < 0.6 else lines[i].lstrip()
    elif op == "garbage":
        lines.insert(i, rng.choice(GARBAGE))
    elif op == "key":
        m = re.match(r"^(\s*)([A-Za-z_]+)(:.*)$", lines[i])
        if m and len(m.group(2)) > 1:
            k = list(m.group(2))
            j = rng.randrange(len(k))
            if rng.random() < 0.5:
                del k[j]
            else:
                k.insert(j, rng.choice("abcxyz_"))
            lines[i] = m.group(1) + "".join(k) + m.group(3)
    elif op == "value":
        m = re.match(r"^(\s*[A-Za-z_]+:\s*)(.+)$", lines[i])
        if m:
            key = m.group(1).strip().rstrip(":").strip()
            choices = SMALL if (for_run and key in SIZE_KEYS) else EXTREME
            if "{" in m.group(2) and rng.random() < 0.7:  # a flow map: replace one of its values
                parts = re.split(r"(:\s*)", m.group(2))
                vals = [j for j in range(2, len(parts), 2)]
                j = rng.choice(vals)
                inner_key = parts[j - 2].split(",")[-1].strip(" {")
                choices = SMALL if (for_run and inner_key in SIZE_KEYS) else EXTREME
                tail = re.match(r"^[^,}]*(.*)$", parts[j]).group(1)
                parts[j] = rng.choice(choices) + tail
                lines[i] = m.group(1) + "".join(parts)
            else:
                lines[i] = m.group(1) + rng.choice(choices)
    elif op == "truncate":
        cut = rng.randrange(1, len(text))
        return text[:cut]
    elif op == "document":
        lines += ["---", "name: second"]
    return "\n".join(lines)


def list_domains(tadell):
    """The domain names of `tadell list` (its "domains:" section)."""
    p = subprocess.run([tadell, "list"], capture_output=True, text=True, timeout=60)
    if p.returncode != 0:
        raise RuntimeError("%s list: exit %d: %s" % (tadell, p.returncode, p.stderr.strip()[-300:]))
    domains, section = [], None
    for line in p.stdout.splitlines():
        if line and not line[0].isspace():
            section = line.strip().rstrip(":")
        elif section == "domains" and line.strip():
            domains.append(line.split()[0])
    if not domains:
        raise RuntimeError("%s list printed no domains" % tadell)
    return domains


def derived_simulate_args(tadell, repo, domain, tmp, timeout):
    """Valid simulate arguments of DOMAIN: the first training task (its
    parameters and x0) of a one-trial run of configs/smoke.yaml on it, and
    that task's single-task PG policy."""
    out = os.path.join(tmp, "simulate-args-" + domain)
    cmd = [tadell, "run", os.path.join(repo, "configs", "smoke.yaml"), "domain.name=" + domain, "trials=1",
           "methods=[pg]", "experiments=[policies]", "--out", out, "--threads", "1"]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    if p.returncode != 0:
        raise RuntimeError("%s: exit %d: %s" % (" ".join(cmd), p.returncode, p.stderr.strip()[-300:]))
    with open(os.path.join(out, "tasks.csv")) as f:
        task = next(csv.DictReader(f))
    with open(os.path.join(out, "policies.csv")) as f:
        policy = next(csv.DictReader(f))
    names = list(task)[list(task).index("task") + 1:]
    params = [k for k in names if not k.startswith("x0_")]
    shutil.rmtree(out, ignore_errors=True)
    return ["--task", ",".join("%s=%s" % (k, task[k]) for k in params),
            "--x0", ",".join(task[k] for k in names if k.startswith("x0_")),
            "--theta", ",".join(v for k, v in policy.items() if k.startswith("theta_"))]


def simulate_table(tadell, repo, tmp, timeout):
    """Domain -> valid simulate arguments, for every domain of `tadell list`."""
    return {d: list(SIMULATE[d]) if d in SIMULATE else derived_simulate_args(tadell, repo, d, tmp, timeout)
            for d in list_domains(tadell)}


def action_dim(sim_args):
    """The action dimension: --theta has action x state dimension entries."""
    n = {sim_args[i]: len(sim_args[i + 1].split(",")) for i in range(0, len(sim_args) - 1, 2)}
    return n["--theta"] // n["--x0"]


def make_cases(repo, rng, n, tmp, simulate):
    configs = sorted(f for f in os.listdir(os.path.join(repo, "configs")) if f.endswith(".yaml"))
    texts = {c: open(os.path.join(repo, "configs", c)).read() for c in configs}
    smoke = os.path.join(repo, "configs", "smoke.yaml")
    cases = []
    for i in range(n):
        kind = ["config", "config", "override", "simulate"][i % 4]
        if kind == "config":
            name = "smoke.yaml" if i % 8 == 0 else rng.choice(configs)
            for_run = name == "smoke.yaml"
            path = os.path.join(tmp, "case%04d.yaml" % i)
            files = {path: mutate_config(rng, texts[name], for_run)}
            cases.append(Case("config", ["validate", path], "config", files,
                              run_dir=os.path.join(tmp, "run%04d" % i) if for_run else None))
        elif kind == "override":
            key = rng.choice(OVERRIDE_KEYS)
            value = rng.choice(SMALL if key.split(".")[-1] in SIZE_KEYS else EXTREME)
            arg = "%s=%s" % (key, value) if rng.random() < 0.95 else key
            cases.append(Case("override", ["validate", smoke, arg], arg,
                              run_dir=os.path.join(tmp, "run%04d" % i)))
        else:
            domain = rng.choice(sorted(simulate))
            args = ["simulate", "--domain", domain] + list(simulate[domain])
            op = rng.choice(["option", "option", "task", "x0", "theta", "drop", "actions", "domain"])
            expect = None
            files = {}
            fail_reward = -10.0
            if op == "option":
                opt, val = rng.choice(SIM_OPTIONS), rng.choice(SIM_VALUES)
                args += [opt, val]
                expect = opt
                if opt == "--fail-reward":
                    try:
                        fail_reward = float(val)
                    except ValueError:
                        pass
            elif op in ("task", "x0", "theta"):
                j = args.index("--" + op) + 1
                parts = args[j].split(",")
                k = rng.randrange(len(parts))
                how = rng.choice(["value", "drop", "extra", "name"])
                if how == "value":
                    prefix = parts[k].split("=")[0] + "=" if "=" in parts[k] else ""
                    parts[k] = prefix + rng.choice(SIM_VALUES)
                elif how == "drop" and len(parts) > 1:
                    del parts[k]
                elif how == "extra":
                    parts.append(rng.choice(["1", "x=1", "nan", ""]))
                elif how == "name" and "=" in parts[k]:
                    parts[k] = "zz" + parts[k]
                args[j] = ",".join(parts)
                expect = ["--" + op] + ([parts[k].split("=")[0]] if op == "task" and k < len(parts)
                                        and parts[k].split("=")[0] else [])
            elif op == "drop":
                j = rng.choice([3, 5, 7])
                expect = args[j]
                del args[j:j + 2]
            elif op == "domain":
                args[2] = rng.choice(["", "sm2", "cart-pole", "SM", "quad"])
                expect = ["--domain", "domain '%s'" % args[2]]
            else:
                path = os.path.join(tmp, "actions%04d.csv" % i)
                dim = action_dim(simulate[domain])
                content = rng.choice([
                    b"", b"\x00\x01\xff\xfe" * 8, b"nan" + b",0" * (dim - 1) + b"\n",
                    (",".join(["1"] * (dim + 1)) + "\n").encode(), b"a,b,c\n", b"1e309\n",
                    ("\n".join([",".join(["0.1"] * dim)] * 3) + "\n1\n").encode(), b"\n\n\n",
                    (",".join(["inf"] * dim) + "\n").encode()])
                files = {path: content}
                j = args.index("--theta")
                args[j:j + 2] = ["--actions", path]
                expect = path
            cases.append(Case("simulate", args, expect, files, fail_reward=fail_reward))
    return cases


SWEEP_VALID = {"pg.sigma": ["0.1", "0.5", "1"], "trials": ["1", "2", "3"], "seed": ["1", "2", "3"],
               "tadell.mu": ["0.1", "1", "10"], "pg.theta_init": ["[0,0]", "[-1,-1]", "[]"],
               "methods": ["[pg]", "[pg,tadell]", "[tadell, sinapov]"]}


def make_sweep_cases(repo, rng, n, tmp):
    smoke = os.path.join(repo, "configs", "smoke.yaml")
    cases = []
    for i in range(n):
        if i % 4 == 3:
            path = os.path.join(tmp, "grid%04d.yaml" % i)
            key = rng.choice(OVERRIDE_KEYS)
            content = rng.choice([
                "%s: [%s, %s]\n" % (key, rng.choice(EXTREME), rng.choice(SMALL)),
                "%s: %s\n" % (key, rng.choice(EXTREME)),
                "%s: [1, 2]\n%s: [3]\n" % (key, key),
                "%s: []\n" % key, "", "- 1\n- 2\n", rng.choice(GARBAGE) + "\n",
                "%s,%s: [1, 2]\n" % (key, rng.choice(OVERRIDE_KEYS))])
            cases.append(Case("sweep", ["sweep", smoke, "--grid", path, "--dry-run"], [path],
                              {path: content}))
            continue
        args = []
        expect = []
        for _ in range(rng.choice([1, 1, 2])):
            if rng.random() < 0.4:
                # Mostly valid: the fuzzed part is then the separators and brackets.
                key = rng.choice(sorted(SWEEP_VALID))
                keys = [key]
                values = rng.sample(SWEEP_VALID[key], rng.choice([1, 2, 3]))
            else:
                keys = [rng.choice(OVERRIDE_KEYS) for _ in range(rng.choice([1, 1, 1, 2]))]
                values = [rng.choice(SMALL if k.split(".")[-1] in SIZE_KEYS else EXTREME)
                          for k in keys for _ in range(rng.choice([1, 2, 3]))]
            sep = rng.choice([",", ",", "|", ",,", "|,"])
            text = sep.join(values)
            if rng.random() < 0.15:
                text = rng.choice(["[", "]", "'", "{", ""]) + text
            arg = ",".join(keys) + "=" + text
            args.append(arg)
            expect += [arg] + ["'%s'" % k for k in keys if k] + [" %s " % k for k in keys if k]
        cases.append(Case("sweep", ["sweep", smoke] + args + ["--dry-run"], expect))
    return cases


# Keys every summary.json has (lib/results/summary_schema.h): at the top, in
# a cell (first, last, auc of a phase's method; reward, jumpstart of a
# zero-shot method), a curve, a phase's method and a zero-shot method; every
# key of an entry of a list, of bootstrap and of a coherence entry.
REPORT_TOP = ["name", "domain", "trials", "statistic", "phases", "zero_shot", "bootstrap",
              "comparisons"]
REPORT_CELL = {"mean", "se", "n", "ci"}


def summary_places(v, path=()):
    """(path, value) of every value inside V, depth first."""
    if isinstance(v, dict):
        for k, x in v.items():
            yield path + (k,), x
            yield from summary_places(x, path + (k,))
    elif isinstance(v, list):
        for i, x in enumerate(v):
            yield path + (i,), x
            yield from summary_places(x, path + (i,))


def required_key(path):
    """Whether every summary.json with intervals has the key at PATH."""
    if len(path) == 1:
        return path[0] in REPORT_TOP
    top, last, parent = path[0], path[-1], path[-2]
    if isinstance(parent, int) or top == "bootstrap":  # an entry of a list
        return top in ("comparisons", "zero_shot_vs_trained", "study_comparisons",
                       "probability_of_improvement", "coherence", "bootstrap")
    if top == "phases" and len(path) == 4:
        return last == "iterations"
    if top == "phases" and len(path) == 5 and parent in ("first", "last", "auc"):
        return last in REPORT_CELL
    if top == "phases" and len(path) == 5 and parent == "curve":
        return last in ("mean", "se", "ci_lo", "ci_hi")
    if top == "zero_shot" and len(path) == 3:
        return last in ("reward", "jumpstart")
    if top == "zero_shot" and len(path) == 4:
        return last in REPORT_CELL
    if top == "studies" and len(path) == 5:
        return last in ("reward", "jumpstart")
    if top == "studies" and len(path) == 6:
        return last in ("mean", "se", "n")
    return False


def key_path(path):
    """PATH as tadell names it: phases.learning.tadell.curve.mean[3], a key
    that is no plain name quoted (studies.feature_subsets["m+d"])."""
    out = ""
    for k in path:
        if isinstance(k, int):
            out += "[%d]" % k
        elif re.fullmatch(r"[A-Za-z0-9_-]+", k):
            out += ("." if out else "") + k
        else:
            out += '[%s]' % json.dumps(k)
    return out


def mutate_summary(rng, base):
    """A malformed copy of BASE and the key path the rejection must name."""
    places = list(summary_places(base))
    op = rng.choice(["type", "type", "type", "count", "object", "missing", "missing", "empty"])
    if op == "empty":
        return {}, "name"
    s = json.loads(json.dumps(base))
    if op == "missing":
        path = rng.choice([p for p, _ in places if not isinstance(p[-1], int) and required_key(p)])
        target = s
        for k in path[:-1]:
            target = target[k]
        del target[path[-1]]
        return s, key_path(path)
    if op == "type":
        path, v = rng.choice([(p, v) for p, v in places
                              if v is None or isinstance(v, (str, float, int)) and not isinstance(v, bool)])
        value = rng.choice([1, True, None, [], {}] if isinstance(v, str) else
                           ["0.5", True, False, [1], [], {"mean": 1}, {}])
    elif op == "count":
        path, _ = rng.choice([(p, v) for p, v in places if type(v) is int])
        # A count is at most 2^31 - 1; the seed, any 64-bit unsigned integer.
        value = rng.choice([2.5, -1, "3", 1e10] + ([] if path == ("bootstrap", "seed") else [3000000000]))
    else:
        path, _ = rng.choice([(p, v) for p, v in places if isinstance(v, (dict, list))])
        value = rng.choice([3, 0.5, "x", True])
    target = s
    for k in path[:-1]:
        target = target[k]
    target[path[-1]] = value
    return s, key_path(path)


def make_report_cases(repo, rng, n, tmp):
    with open(os.path.join(repo, "tests", "golden", "summary.json")) as f:
        base = json.load(f)
    cases = []
    for i in range(n):
        run_dir = os.path.join(tmp, "report%04d" % i)
        os.makedirs(run_dir, exist_ok=True)
        summary, where = mutate_summary(rng, base)
        path = os.path.join(run_dir, "summary.json")
        cases.append(Case("report", ["report", run_dir], [path + ": " + where + " "],
                          {path: json.dumps(summary, indent=2)}))
    return cases


def run(tadell, args, timeout):
    try:
        p = subprocess.run([tadell] + args, capture_output=True, timeout=timeout)
        return p.returncode, p.stdout.decode(errors="replace"), p.stderr.decode(errors="replace")
    except subprocess.TimeoutExpired:
        return None, "", ""


def nan_in_run(d):
    for root, _, files in os.walk(d):
        for f in files:
            path = os.path.join(root, f)
            if f.endswith(".csv"):
                with open(path, errors="replace") as fh:
                    for n, line in enumerate(fh, 1):
                        if NAN_TOKEN.search(line):
                            return "%s:%d: %s" % (path, n, line.strip()[:120])
            elif root.endswith("models") and f.endswith(".json"):
                def walk(v, where):
                    """The path of the first null inside an array, or None.
                    Sinapov's transferability is null on its diagonal by
                    design (docs/results.md)."""
                    if isinstance(v, dict):
                        for k, x in v.items():
                            r = walk(x, where + "." + k)
                            if r:
                                return r
                    elif isinstance(v, list):
                        m = re.search(r"\.transferability\[(\d+)\]$", where)
                        for i, x in enumerate(v):
                            if x is None and not (m and int(m.group(1)) == i):
                                return "%s[%d]" % (where, i)
                            r = walk(x, "%s[%d]" % (where, i))
                            if r:
                                return r
                    return None
                with open(path) as fh:
                    bad = walk(json.load(fh), "")
                if bad:
                    return "%s: null in %s" % (path, bad)
    return None


def check_simulate_output(out, fail_reward):
    lines = out.strip().split("\n")
    if not lines or not lines[0].startswith("t,"):
        return "no CSV header"
    for n, line in enumerate(lines[1:], 2):
        fields = line.split(",")
        if any(NAN_TOKEN.search(f) for f in fields):
            try:
                r = float(fields[-1])
            except ValueError:
                return "line %d: %s" % (n, line)
            if r != fail_reward:
                return "line %d: %s" % (n, line)
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("tadell")
    ap.add_argument("repo")
    ap.add_argument("--cases", type=int, default=300)
    ap.add_argument("--sweep-cases", type=int, default=60)
    ap.add_argument("--report-cases", type=int, default=20)
    ap.add_argument("--seed", type=int, default=14)
    ap.add_argument("--timeout", type=float, default=60.0)
    ap.add_argument("--supervised-data-cases", type=int, default=40,
                    help="generated CSV data sets of supervised_cases.py")
    ap.add_argument("--sigint-limit", type=float, default=0.5,
                    help="seconds a supervised run may take to stop after SIGINT")
    ap.add_argument("--strict", action="store_true", help="also fail on rejections without a location")
    ap.add_argument("--keep", help="keep the cases in this directory")
    args = ap.parse_args()
    rng = random.Random(args.seed)
    tmp = args.keep or tempfile.mkdtemp(prefix="tadell-fuzz-")
    os.makedirs(tmp, exist_ok=True)
    counts = {k: 0 for k in ["tried", "rejected clearly", "rejected without a location", "accepted",
                             "runs", "crash", "hang", "nan", "partial", "bad exit"]}
    problems = []
    try:
        try:
            simulate = simulate_table(args.tadell, args.repo, tmp, args.timeout)
        except (RuntimeError, OSError, StopIteration, subprocess.TimeoutExpired) as e:
            print("fuzz_cli: no simulate arguments for the domains of `tadell list`: %s" % e)
            return 1
        cases = make_cases(args.repo, rng, args.cases, tmp, simulate)
        cases += make_sweep_cases(args.repo, random.Random(args.seed + 1), args.sweep_cases, tmp)
        cases += make_report_cases(args.repo, random.Random(args.seed + 2), args.report_cases, tmp)
        for case in cases:
            for path, content in case.files.items():
                with open(path, "wb") as f:
                    f.write(content.encode() if isinstance(content, str) else content)
            counts["tried"] += 1
            rc, out, err = run(args.tadell, case.args, args.timeout)
            label = " ".join(case.args)[:200]
            if rc is None:
                counts["hang"] += 1
                problems.append("hang (> %g s): %s" % (args.timeout, label))
                continue
            if rc < 0 or rc >= 128 or "Sanitizer" in err or "runtime error:" in err:
                counts["crash"] += 1
                problems.append("crash (exit %d): %s\n    %s" % (rc, label, err.strip()[-300:]))
                continue
            if rc not in (0, 2) or (rc == 0 and case.kind == "report"):
                counts["bad exit"] += 1
                what = " (a malformed summary.json accepted)" if rc == 0 else ""
                problems.append("exit %d%s: %s\n    %s" % (rc, what, label, err.strip()[-300:]))
                continue
            if rc == 2:
                message = err.strip()
                if BUILD_PATH.search(message):
                    counts["bad exit"] += 1
                    problems.append("build path in the message: %s\n    %s" % (label, message[-300:]))
                    continue
                if case.kind == "config":
                    # file:line:col, or file: 'key' for a default the file lacks
                    located = re.search(re.escape(case.args[-1]) + r":(\d+|\s+'|\s+no keys)",
                                        message) is not None
                elif case.kind == "override":
                    key = case.expect.split("=")[0]
                    located = case.expect in message or (key and ("'%s'" % key in message or
                                                                  " %s " % key in message))
                else:
                    expect = case.expect if isinstance(case.expect, list) else [case.expect]
                    located = any(e and e in message for e in expect)
                    if case.kind == "sweep" and "sweep point " in message:
                        # A value the config refuses: named by its point and override.
                        located = located or "command-line override '" in message
                    if case.kind == "sweep" and "nothing varies" in message:
                        located = True  # fixed overrides only: about the command, not a value
                if located:
                    counts["rejected clearly"] += 1
                else:
                    counts["rejected without a location"] += 1
                    problems.append("rejected without a location: %s\n    %s" % (label, message[-300:]))
                continue
            counts["accepted"] += 1
            if case.kind == "simulate":
                bad = check_simulate_output(out, case.fail_reward)
                if bad:
                    counts["nan"] += 1
                    problems.append("nan in simulate output: %s\n    %s" % (label, bad))
                continue
            if case.run_dir is None:
                continue
            # It validates: run it (small by construction), into a new directory.
            run_args = ["run"] + case.args[1:] + ["--out", case.run_dir, "--threads", "2"]
            counts["runs"] += 1
            rc, out, err = run(args.tadell, run_args, args.timeout)
            label = " ".join(run_args)[:200]
            if rc is None:
                counts["hang"] += 1
                problems.append("hang (> %g s): %s" % (args.timeout, label))
            elif rc < 0 or rc >= 128 or "Sanitizer" in err or "runtime error:" in err:
                counts["crash"] += 1
                problems.append("crash (exit %d): %s\n    %s" % (rc, label, err.strip()[-300:]))
            elif rc not in (0, 1, 2):
                counts["bad exit"] += 1
                problems.append("exit %d: %s\n    %s" % (rc, label, err.strip()[-300:]))
            elif rc != 0 and os.path.exists(os.path.join(case.run_dir, "summary.json")):
                counts["partial"] += 1
                problems.append("failed run left summary.json: %s" % label)
            elif rc == 0:
                bad = nan_in_run(case.run_dir)
                if bad:
                    counts["nan"] += 1
                    problems.append("nan in a completed run: %s\n    %s" % (label, bad))
            if os.path.isdir(case.run_dir) and not args.keep:
                shutil.rmtree(case.run_dir)
        refusal_counts, refusal_problems = refusals.run_refusals(args.tadell, args.repo, tmp,
                                                                  args.timeout)
        counts.update(refusal_counts)
        problems += refusal_problems
        sup_counts, sup_problems = supervised_cases.run_supervised(
            args.tadell, args.repo, tmp, args.timeout, args.supervised_data_cases, args.seed,
            args.sigint_limit)
        counts.update({"supervised " + k: v for k, v in sup_counts.items()})
        problems += sup_problems
    finally:
        if not args.keep:
            shutil.rmtree(tmp, ignore_errors=True)
    for p in problems:
        print(p)
    print("fuzz_cli (seed %d): " % args.seed + ", ".join("%s %d" % (k, v) for k, v in counts.items()))
    hard = sum(counts[k] for k in ["crash", "hang", "nan", "partial", "bad exit",
                                   "wrongly accepted", "changed"])
    hard += sum(counts.get("supervised " + k, 0) for k in supervised_cases.HARD)
    if args.strict:
        hard += counts["rejected without a location"] + counts["refused without a location"]
        hard += sum(counts.get("supervised " + k, 0) for k in supervised_cases.UNLOCATED)
    return 1 if hard else 0


if __name__ == "__main__":
    sys.exit(main())
