"""Inputs tadell must refuse, each with a message naming its file, key or flag.

The fuzzer's random cases (fuzz_cli.py) find inputs that crash, hang or are
rejected without a location; these fixed cases are the other half: inputs
that were once accepted silently or half-way (a merge into another run's
directory, a sweep of equal points, a malformed summary.json, ...). Each must
exit 2 with a message holding one of its `expect` strings; exit 0 is counted
as "wrongly accepted", and `unchanged` files must keep every byte.

run_refusals(tadell, repo, tmp, timeout) returns (counts, problems).
"""
import json
import os
import shutil
import subprocess

SMOKE_ONE = ["trials=1", "session_iterations=2", "evaluation.iterations=2",
             "warm_start.iterations=2", "sinapov.pg_iterations=1",
             "experiments=[learning, zero_shot]"]


def _run(tadell, args, timeout, cwd):
    try:
        p = subprocess.run([tadell] + args, capture_output=True, timeout=timeout, cwd=cwd)
        return p.returncode, p.stderr.decode(errors="replace")
    except subprocess.TimeoutExpired:
        return None, ""


def _tree(d):
    """Every file below d and its bytes."""
    out = {}
    for root, _, files in os.walk(d):
        for f in files:
            path = os.path.join(root, f)
            with open(path, "rb") as fh:
                out[os.path.relpath(path, d)] = fh.read()
    return out


def _model_case(run, tmp, name, field, value):
    models = os.path.join(run, "models")
    with open(os.path.join(models, "tadell_trial0.json")) as f:
        model = json.load(f)
    model[field] = value
    path = os.path.join(models, "fuzz_%s.json" % name)
    with open(path, "w") as f:
        json.dump(model, f)
    return path


def _summary_case(tmp, name, edit):
    """A copy of the smoke run's directory whose summary.json `edit` changed."""
    d = os.path.join(tmp, "report_" + name)
    with open(os.path.join(tmp, "run", "summary.json")) as f:
        summary = json.load(f)
    summary = edit(summary)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "summary.json"), "w") as f:
        json.dump(summary, f)
    return d


def _setitem(path, value):
    def edit(s):
        cur = s
        for k in path[:-1]:
            cur = cur[k]
        cur[path[-1]] = value
        return s
    return edit


def make_refusals(tadell, repo, tmp, timeout):
    """The cases, after preparing the runs they need in tmp."""
    smoke = os.path.join(repo, "configs", "smoke.yaml")
    run = os.path.join(tmp, "run")
    for args in (["run", smoke] + SMOKE_ONE + ["--out", run],
                 ["run", smoke, "trials=2"] + SMOKE_ONE[1:] + ["--shard", "0/2", "--out", os.path.join(tmp, "src")],
                 ["run", smoke, "trials=2"] + SMOKE_ONE[1:] + ["--shard", "1/2", "--out", os.path.join(tmp, "src")],
                 ["run", smoke, "trials=2"] + SMOKE_ONE[1:] + ["--out", os.path.join(tmp, "killed")]):
        rc, err = _run(tadell, args, timeout, tmp)
        if rc != 0:
            raise RuntimeError("fuzz refusals: %s failed: %s" % (" ".join(args), err[-300:]))
    # The run of the same config that was killed: meta.json says running.
    killed = os.path.join(tmp, "killed")
    with open(os.path.join(killed, "meta.json")) as f:
        meta = json.load(f)
    meta["status"] = "running"
    with open(os.path.join(killed, "meta.json"), "w") as f:
        json.dump(meta, f, indent=2)
    os.remove(os.path.join(killed, "summary.json"))
    task = "--task", "k=1,m=1,d=0.1"
    sweep = ["sweep", smoke]
    cases = [
        # merge --out never adopts another run's directory
        (["merge", os.path.join(tmp, "src"), "--out", killed], ["not the merge's"], [killed]),
        # a sweep of equal points, a key set twice as a fixed override
        (sweep + ['pg.sigma=0.5,"0.5"', "--dry-run"], ["same config"], []),
        (sweep + ["pg.sigma=0.1,0.10", "--dry-run"], ["same config"], []),
        (sweep + ["pg.sigma=1,1.0", "--dry-run"], ["same config"], []),
        (sweep + ["pg.sigma=0.1,1e-1", "--dry-run"], ["same config"], []),
        (sweep + ["seed=1,01", "--dry-run"], ["same config"], []),
        (sweep + ["pg.theta_init=[1,2]|[1, 2]", "--dry-run"], ["same config"], []),
        (sweep + ["pg.sigma=0.1", "pg.sigma=0.2", "tadell.mu=1,2", "--dry-run"],
         ["'pg.sigma' is set twice"], []),
        # resources, and --dry-run applying every check of the real run
        (["validate", smoke, "tasks.train=100000000"], ["GiB of memory"], []),
        (sweep + ["pg.sigma=1,2", "--shard", "0/0", "--dry-run"], ["--shard"], []),
        (sweep + ["pg.sigma=1,2", "--shard", "2/2", "--dry-run"], ["--shard"], []),
        (sweep + ["pg.sigma=1,2", "--shard", "-1/2", "--dry-run"], ["--shard"], []),
        (sweep + ["pg.sigma=1,2", "--shard", "a/b", "--dry-run"], ["--shard"], []),
        # messages naming the file or key
        (sweep + ["pg.sigma=1,2", "--grid", tmp, "--dry-run"], ["--grid"], []),
        (sweep + ["pg.sigma=1,2", "--grid"], ["--grid"], []),
        (sweep + ["pg.sigma=1,2", "--grid", "", "--dry-run"], ["--grid"], []),
        (["run", smoke, "name=ab\udcffc"], ["UTF-8"], []),
        (["validate", smoke, "domain.name=s\udcffm"], ["UTF-8"], []),
        (["run", smoke, "--out", ""], ["--out"], []),
        (["predict", "--model", _model_case(run, tmp, "mu", "zero_shot_mu", -1)] + list(task),
         ["zero_shot_mu"], []),
        (["predict", "--model", _model_case(run, tmp, "mu_text", "zero_shot_mu", "x")] + list(task),
         ["zero_shot_mu"], []),
        (["predict", "--model", _model_case(run, tmp, "trial", "trial", 99)] + list(task),
         ["trial 99"], []),
        (["predict", "--model", os.path.join(run, "models", "tadell_trial0.json")] + list(task) +
         ["--simulate", "--steps", "0"], ["--steps"], []),
        (["predict", "--model", os.path.join(run, "models", "tadell_trial0.json")] + list(task) +
         ["--simulate", "--steps", "1000001"], ["--steps"], []),
        (["predict", "--model", os.path.join(run, "models", "tadell_trial0.json")] + list(task) +
         ["--simulate", "--seed", "-1"], ["--seed"], []),
        (["simulate", "--domain", "sm", "--task", "m=1,d=0.1,k=2", "--x0", "1,0", "--theta",
          "-1,-0.5", "--seed", "-1"], ["--seed"], []),
        # report reads strictly
        (["report", _summary_case(tmp, "empty", lambda s: {})], ["summary.json"], []),
    ]
    for name, path, value in [
            ("string", ["zero_shot", "tadell", "reward", "mean"], "x"),
            ("bool", ["zero_shot", "tadell", "reward", "mean"], True),
            ("list", ["zero_shot", "tadell", "unstable_fraction"], [1]),
            ("object", ["phases", "learning", "pg", "curve", "mean"], {"a": 1}),
            ("trials", ["trials"], "two")]:
        d = _summary_case(tmp, name, _setitem(path, value))
        cases.append((["report", d], [path[-1]], []))
    return cases


def run_refusals(tadell, repo, tmp, timeout):
    tadell, repo = os.path.abspath(tadell), os.path.abspath(repo)  # the cases run in `work`
    counts = {"refusals tried": 0, "refused clearly": 0, "refused without a location": 0,
              "wrongly accepted": 0, "changed": 0}
    problems = []
    work = os.path.join(tmp, "refusals")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    for args, expect, unchanged in make_refusals(tadell, repo, work, timeout):
        # Arguments with \udcff stand for a byte that is not UTF-8 (0xff).
        args = [a.encode("utf-8", "surrogateescape") for a in args]
        before = {d: _tree(d) for d in unchanged}
        counts["refusals tried"] += 1
        label = b" ".join(args).decode(errors="replace")[:200]
        rc, err = _run(tadell, args, timeout, work)
        if rc == 0:
            counts["wrongly accepted"] += 1
            problems.append("wrongly accepted: %s" % label)
        elif rc != 2:
            counts["refused without a location"] += 1
            problems.append("exit %s, not 2: %s\n    %s" % (rc, label, err.strip()[-300:]))
        elif any(e in err for e in expect):
            counts["refused clearly"] += 1
        else:
            counts["refused without a location"] += 1
            problems.append("refused without naming %s: %s\n    %s" % (expect, label, err.strip()[-300:]))
        for d in unchanged:
            if _tree(d) != before[d]:
                counts["changed"] += 1
                problems.append("a refused command changed %s: %s" % (d, label))
    return counts, problems
