"""The supervised family's inputs and the shared machinery, held to the RL family's refusals.

Three parts, run by fuzz_cli.py after its other cases (or alone, see main):

  refusals   fixed inputs that must be refused (exit 2, with a message holding
             one of the case's `expect` strings) or make the run fail (exit
             1, meta.json "failed", the cause named): tasks whose evaluation
             or training part lacks a class, constant targets, min_samples 1
             and 2, split.samples 0.999, extreme cells; sizes (passes, trials,
             the synthetic sizes, k); a gzip stream with trailing data, task
             names that are not UTF-8, `+-1`; a merge of units whose saved
             models hold "x" or null (both families); empty, keyless, CR-only
             and oversized configs, a 300-byte name; --force on the working
             directory, its parent, a directory holding .git, the run's own
             data or config; sweeps of points equal after parsing; report of
             a supervised summary.json with malformed metrics or methods, or
             a number that overflows; messages that show a BOM and control
             characters as escapes and cut long values; predict of a
             supervised model; descriptor_ridge.ridge=1e308.
  data       generated CSV data sets (shapes, number forms, extreme values,
             gzip corruption, encodings) run with `tadell run`: each must
             exit 0 with no nan, inf or null in its results and exactly the
             rows and tasks the generator wrote (no silent change of the
             data), or exit 2 naming the data file (and its line), or fail
             with the run marked failed; never a signal or a hang.
  sigint     SIGINT inside a long supervised lifelong stream: the run must
             stop within --sigint-limit seconds with meta.json "interrupted".

run_supervised(tadell, repo, tmp, timeout, data_cases, seed, sigint_limit)
returns (counts, problems).

usage (alone): supervised_cases.py TADELL REPO [--data-cases N] [--seed S] [--sigint-limit SEC]
"""
import argparse
import gzip
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import refusals  # noqa: E402  (beside this file)

NAN_WORDS = ("nan", "inf", "-inf")
# The counts that fail the fuzzer, and those that fail it with --strict.
HARD = ["wrongly accepted", "crashed", "changed", "data silently changed", "data nan",
        "data crashed", "sigint late"]
UNLOCATED = ["refused without a location", "data rejected without a location"]


def _run(tadell, args, timeout, cwd, env=None):
    try:
        p = subprocess.run([tadell] + args, capture_output=True, timeout=timeout, cwd=cwd, env=env)
        return p.returncode, p.stderr.decode(errors="replace"), p.stdout.decode(errors="replace")
    except subprocess.TimeoutExpired:
        return None, "", ""


def _tree(d):
    out = {}
    for root, dirs, files in os.walk(d):
        for f in dirs + files:
            path = os.path.join(root, f)
            rel = os.path.relpath(path, d)
            if os.path.isfile(path):
                with open(path, "rb") as fh:
                    out[rel] = fh.read()
            else:
                out[rel] = None
    return out


# ----------------------------------------------------------------------------
# Data sets

def rows_of(rng, tasks, n, problem, extra_cols=0):
    """Rows [task, x1, x2, x3, m, y] of `tasks` tasks of n samples each, as text."""
    rows = []
    for t, name in enumerate(tasks):
        m = "%.3f" % (0.5 * t + 1)
        w = [rng.gauss(0, 1) for _ in range(3)]
        labels = [i % 2 for i in range(n)]
        rng.shuffle(labels)
        for i in range(n):
            x = [rng.gauss(0, 1) for _ in range(3)]
            f = sum(a * b for a, b in zip(w, x))
            y = labels[i] if problem == "classification" else f + 0.1 * rng.gauss(0, 1)
            rows.append([name] + ["%.6g" % v for v in x] + [m, "%.6g" % y if problem == "regression" else str(y)])
    return rows


HEADER = ["task", "x1", "x2", "x3", "m", "y"]


def csv_text(header, rows, eol="\n"):
    return eol.join(",".join(r) for r in [header] + rows) + eol


def config_text(data_file, problem="regression", extra="", csv_extra="", methods=None):
    methods = methods or "[single_task, ella, tadell, pooled, mean, descriptor_ridge]"
    return ("family: supervised\nname: fz\nseed: 1\ntrials: 1\n"
            "data:\n  name: fz\n  source: csv\n  csv:\n"
            "    file: %s\n    problem: %s\n    task: task\n    features: [x1..x3]\n"
            "    target: y\n    descriptor: [m]\n    min_samples: 2\n%s"
            "split: {train: 0.5, tune: 0, samples: 0.5}\n"
            "methods: %s\nexperiments: [learning, zero_shot]\n"
            "ella: {k: 2}\ntadell: {k: 2}\n%s") % (data_file, problem, csv_extra, methods, extra)


def write(path, content):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(content.encode("utf-8", "surrogateescape") if isinstance(content, str) else content)
    return path


def data_case(tmp, name, rows, problem="regression", header=HEADER, raw=None, gz=False, csv_extra="",
              extra=""):
    """A data file and its config; returns the config's path."""
    d = os.path.join(tmp, name)
    data = os.path.join(d, "data.csv" + (".gz" if gz else ""))
    content = raw if raw is not None else csv_text(header, rows)
    if isinstance(content, str):
        content = content.encode("utf-8", "surrogateescape")
    write(data, gzip.compress(content, mtime=0) if gz and raw is None else content)
    return write(os.path.join(d, "config.yaml"), config_text(data, problem, extra, csv_extra))


# ----------------------------------------------------------------------------
# Fixed refusals

def smoke_like_supervised(repo):
    return os.path.join(repo, "configs", "synthetic_regression.yaml")


SYN_SMALL = ["trials=1", "data.synthetic.tasks=12", "data.synthetic.samples=20",
             "experiments=[learning, zero_shot]", "ella.k=2", "tadell.k=2", "go_mtl.k=2",
             "tademtl.k=2"]


def make_refusals(tadell, repo, tmp, timeout):
    rng = random.Random(34)
    cases = []  # (args, expect, unchanged dirs, cwd)
    tasks = ["a", "b", "c", "d", "e", "f"]
    good = rows_of(rng, tasks, 20, "regression")
    good_cls = rows_of(rng, tasks, 20, "classification")
    base = data_case(tmp, "good", good)

    def add(args, expect, unchanged=(), cwd=None):
        cases.append((args, expect, list(unchanged), cwd or tmp))

    # 1. evaluation splits, targets and samples checked per task
    one_pos = [r[:] for r in good_cls]
    for r in one_pos:
        if r[0] == "c":
            r[-1] = "0"
    next(r for r in one_pos if r[0] == "c")[-1] = "1"
    add(["validate", data_case(tmp, "one_positive", one_pos, "classification")], ["'c'"])
    one_neg = [r[:] for r in good_cls]
    for r in one_neg:
        if r[0] == "e":
            r[-1] = "1"
    next(r for r in one_neg if r[0] == "e")[-1] = "0"
    add(["validate", data_case(tmp, "one_negative", one_neg, "classification")], ["'e'"])
    const = [r[:] for r in good]
    for r in const:
        if r[0] == "b":
            r[-1] = "3.5"
    add(["validate", data_case(tmp, "constant_target", const)], ["'b'"])
    tiny = [r for r in good if r[0] != "d"] + [r for r in good if r[0] == "d"][:1]
    add(["validate", data_case(tmp, "min_samples1", tiny), "data.csv.min_samples=1"],
        ["'d'", "min_samples"])
    two = [r for r in good if r[0] != "d"] + [r for r in good if r[0] == "d"][:2]
    add(["validate", data_case(tmp, "min_samples2", two)], ["'d'", "min_samples"])
    add(["validate", base, "split.samples=0.999"], ["split.samples"])
    big = [r[:] for r in good]
    big[7][2] = "1e200"
    add(["validate", data_case(tmp, "cell_1e200", big)], ["line 9", ":9"])
    bigy = [r[:] for r in good]
    bigy[3][-1] = "1e200"
    add(["validate", data_case(tmp, "target_1e200", bigy)], ["line 5", ":5"])

    # 2. sizes
    syn = smoke_like_supervised(repo)
    add(["validate", syn, "passes=30000000"], ["passes"])
    add(["validate", syn, "passes=1000000000"], ["passes"])
    add(["validate", base, "trials=2147483647"], ["trials"])
    add(["validate", syn, "data.synthetic.tasks=100000000"], ["data.synthetic.tasks"])
    add(["validate", syn, "data.synthetic.features=1000000"], ["data.synthetic.features"])
    add(["validate", syn, "data.synthetic.features=2147483647"], ["data.synthetic.features"])
    add(["validate", syn, "data.synthetic.samples=2147483647"], ["data.synthetic.samples"])
    add(["validate", syn, "tadell.k=1000000000"], ["tadell.k"])
    add(["validate", syn, "tadell.k=100000"], ["tadell.k"])
    add(["validate", syn, "ella.k=100"], ["ella.k"])
    add(["validate", syn, "tune.k=[2, 100000]"], ["tune.k"])

    # 3. the CSV reader: no silent loss
    text = csv_text(HEADER, good).encode()
    second = csv_text(HEADER, rows_of(rng, ["g"], 20, "regression"))
    second = "\n".join(second.split("\n")[1:]).encode()
    add(["validate", data_case(tmp, "gzip_member", None, raw=gzip.compress(text, mtime=0) +
                               gzip.compress(second, mtime=0), gz=True)], ["gzip"])
    add(["validate", data_case(tmp, "gzip_plain_tail", None, raw=gzip.compress(text, mtime=0) +
                               second, gz=True)], ["gzip"])
    latin = [r[:] for r in good]
    for r in latin:
        if r[0] == "a":
            r[0] = "caf\udce9"
        if r[0] == "b":
            r[0] = "caf\udce8"
    add(["validate", data_case(tmp, "latin1_task", latin)], ["UTF-8"])
    plus = [r[:] for r in good]
    plus[4][1] = "+-1"
    add(["validate", data_case(tmp, "plus_minus", plus)], ["'+-1'"])

    # 5. configs silently ignored
    with open(syn) as f:
        syn_text = f.read()
    add(["validate", write(os.path.join(tmp, "cr.yaml"), syn_text.replace("\n", "\r"))],
        ["CR-only", "no keys"])
    add(["run", write(os.path.join(tmp, "cr_run.yaml"), syn_text.replace("\n", "\r")), "--out",
         os.path.join(tmp, "cr_out")], ["CR-only", "no keys"])
    for name, content in [("empty", ""), ("comments", "# nothing\n# here\n"), ("newlines", "\n\n\n"),
                          ("spaces", "   \n\t\n"), ("null", "~\n"), ("document", "---\n...\n")]:
        add(["validate", write(os.path.join(tmp, name + ".yaml"), content)], ["no keys"])
    big_list = "methods: [" + ", ".join(["single_task"] * 400000) + "]\n"
    add(["validate", write(os.path.join(tmp, "big4.yaml"), "family: supervised\n" + big_list)],
        ["MiB"])
    add(["validate", base, "name=" + "n" * 300], ["'name'"])
    add(["validate", os.path.join(repo, "configs", "smoke.yaml"), "name=" + "n" * 300], ["'name'"])

    # 6. --force moves nothing it must not: each case in a sandbox of its own
    for i, (out, sub) in enumerate([("WORK", ""), (".", ""), ("..", "sub"), ("REPO", ""),
                                    ("data", ""), ("configs", "")]):
        sand = os.path.join(tmp, "sandbox%d" % i)
        os.makedirs(os.path.join(sand, "work", "sub"), exist_ok=True)
        os.makedirs(os.path.join(sand, "repo", ".git"), exist_ok=True)
        write(os.path.join(sand, "repo", "README"), "a checkout\n")
        write(os.path.join(sand, "work", "sub", "keep"), "x\n")
        sdata = write(os.path.join(sand, "work", "data", "data.csv"), csv_text(HEADER, good))
        scfg = write(os.path.join(sand, "work", "configs", "fz.yaml"), config_text(sdata))
        work = os.path.join(sand, "work")
        out = {"WORK": work, "REPO": os.path.join(sand, "repo")}.get(out, out)
        add(["run", scfg, "--out", out, "--force"], ["--force", "--out '"], [sand],
            os.path.join(work, sub))

    # 7. sweep points equal after parsing
    add(["sweep", base, "tadell.mu=0,-0", "--dry-run"], ["same config"])
    add(["sweep", base, "data.csv.features=[x1..x3]|[x1,x2,x3]", "--dry-run"], ["same config"])
    add(["sweep", os.path.join(repo, "configs", "smoke.yaml"), "tadell.mu=0,-0", "--dry-run"],
        ["same config"])
    add(["sweep", base, "tadell.mu=0.5,5e-1", "--dry-run"], ["same config"])

    # 9. messages
    bom = data_case(tmp, "bom", None, raw="\ufeff" + csv_text(HEADER, good))
    add(["validate", bom], ["\\ufeff", "byte-order mark"])
    ctrl = data_case(tmp, "ctrl_header", good, header=["ta\x01sk"] + HEADER[1:])
    add(["validate", ctrl], ["\\x01"])
    cell = [r[:] for r in good]
    cell[2][1] = "1\x1b[31m"
    add(["validate", data_case(tmp, "ctrl_cell", cell)], ["\\x1b"])
    add(["validate", base, "descriptor_ridge.ridge=1e308"], ["descriptor_ridge.ridge"])
    return cases, base


def long_cell_case(tmp, rng):
    good = rows_of(rng, ["a", "b", "c", "d"], 20, "regression")
    good[1][2] = "9" * 5000000 + "x"
    return data_case(tmp, "long_cell", good)


def run_made(tadell, args, timeout, cwd, what):
    rc, err, _ = _run(tadell, args, timeout, cwd)
    if rc != 0:
        raise RuntimeError("supervised fuzz: %s failed (%s): %s" % (what, rc, err[-300:]))


def merge_cases(tadell, repo, tmp, timeout, base):
    """Sharded runs of both families whose units' models were edited: (args, expect, unchanged)."""
    cases = []
    smoke = os.path.join(repo, "configs", "smoke.yaml")
    rl = ["trials=2", "session_iterations=2", "evaluation.iterations=2", "warm_start.iterations=2",
          "sinapov.pg_iterations=1", "experiments=[learning, zero_shot]"]
    for family, cfg, extra in [("supervised", base, ["trials=2"]), ("rl", smoke, rl)]:
        for value_name, value in [("text", "x"), ("null", None)]:
            src = os.path.join(tmp, "merge_%s_%s" % (family, value_name))
            for shard in ("0/2", "1/2"):
                run_made(tadell, ["run", cfg] + extra + ["--shard", shard, "--out", src], timeout,
                         tmp, "a shard")
            out = os.path.join(tmp, "merged_%s_%s" % (family, value_name))
            if corrupt_unit(os.path.join(src, "units", "trial0.json"), value, scalar=False):
                cases.append((["merge", src, "--out", out], ["trial0.json"], [src], tmp, out))
            src2 = src + "_scalar"
            for shard in ("0/2", "1/2"):
                run_made(tadell, ["run", cfg] + extra + ["--shard", shard, "--out", src2], timeout,
                         tmp, "a shard")
            if corrupt_unit(os.path.join(src2, "units", "trial0.json"), value, scalar=True):
                cases.append((["merge", src2, "--out", src2 + "_out"], ["trial0.json"], [src2],
                              tmp, src2 + "_out"))
    return cases


def corrupt_unit(unit, value, scalar):
    """Replaces a number of a learner's saved model in unit file `unit`: the first of its
    first list of numbers, or (scalar) a number-valued key such as mu."""
    with open(unit) as f:
        u = json.load(f)
    for entry in u["result"]["models"]:
        model = entry["model"]
        if scalar:
            key = next((k for k, v in sorted(model.items()) if k in ("mu", "lambda", "zero_shot_mu")
                        and isinstance(v, (int, float))), None)
            if key is None:
                continue
            model[key] = value
        else:
            key = next((k for k, v in sorted(model.items()) if k in ("L", "W") and v), None)
            if key is None:
                continue
            arr = model[key]
            while isinstance(arr[0], list):
                arr = arr[0]
            arr[0] = value
        with open(unit, "w") as f:
            json.dump(u, f)
        return True
    return False


def report_cases(tadell, tmp, timeout, base):
    run = os.path.join(tmp, "sup_run")
    run_made(tadell, ["run", base, "--out", run], timeout, tmp, "the supervised run")
    with open(os.path.join(run, "summary.json")) as f:
        summary = json.load(f)
    cases = []

    def case(name, edit, expect, raw=None):
        d = os.path.join(tmp, "sup_report_" + name)
        os.makedirs(d, exist_ok=True)
        s = json.loads(json.dumps(summary))
        text = raw(json.dumps(s, indent=1)) if raw else json.dumps(edit(s), indent=1)
        write(os.path.join(d, "summary.json"), text)
        cases.append((["report", d], expect, [], tmp))

    metric = next(iter(summary["metrics"]))

    set_path = refusals._setitem  # the edit of refusals.py's summaries

    m = summary["metrics"][metric]
    learning = m["phases"]["learning"]
    method = next(iter(learning))
    case("metric_string", set_path(["metrics", metric, "phases", "learning", method, "auc", "mean"], "x"),
         ["metrics." + metric])
    case("metric_list", set_path(["metrics", metric, "phases", "learning", method], [1]),
         ["metrics." + metric])
    case("metric_obj", set_path(["metrics", metric], 3), ["metrics." + metric])
    case("metrics_list", set_path(["metrics"], [1, 2]), ["metrics"])
    case("methods_null", lambda s: (s.__setitem__("methods", s["methods"][:1] + [None]) or s)
         if "methods" in s else set_path(["metrics", metric, "methods"], [None])(s), ["methods"])
    case("overflow", None, ["key 'trials'"], raw=lambda t: t.replace('"trials": ', '"trials": 1e400, "x": ', 1))
    return cases, run


def run_fixed(tadell, repo, tmp, timeout):
    counts = {"refusals tried": 0, "refused clearly": 0, "refused without a location": 0,
              "wrongly accepted": 0, "crashed": 0, "changed": 0}
    problems = []
    cases, base = make_refusals(tadell, repo, tmp, timeout)
    cases = [c + (None,) for c in cases]
    cases += merge_cases(tadell, repo, tmp, timeout, base)
    rcases, sup_run = report_cases(tadell, tmp, timeout, base)
    cases += [c + (None,) for c in rcases]
    model = next(os.path.join(sup_run, "models", f) for f in sorted(os.listdir(os.path.join(sup_run, "models")))
                 if f.startswith("tadell"))
    cases.append((["predict", "--model", model, "--task", "k=1,m=1,d=0.1"], ["supervised"], [], tmp, None))
    long_cfg = long_cell_case(tmp, random.Random(3))
    for args, expect, unchanged, cwd, out in cases:
        counts["refusals tried"] += 1
        args = [a.encode("utf-8", "surrogateescape") if isinstance(a, str) else a for a in args]
        before = {d: _tree(d) for d in unchanged}
        label = b" ".join(args).decode(errors="replace")[:160]
        rc, err, _ = _run(tadell, args, timeout, cwd)
        tally(counts, problems, rc, err, expect, label, out)
        for d in unchanged:
            if _tree(d) != before[d]:
                counts["changed"] += 1
                problems.append("a refused command changed %s: %s" % (d, label))
    # a bad 5 MB cell: refused with a message of a sane length
    counts["refusals tried"] += 1
    rc, err, _ = _run(tadell, ["validate", long_cfg], timeout, tmp)
    if rc == 2 and len(err) < 4000 and "not a number" in err:
        counts["refused clearly"] += 1
    elif rc == 0:
        counts["wrongly accepted"] += 1
        problems.append("wrongly accepted: a 5 MB cell")
    else:
        counts["refused without a location"] += 1
        problems.append("a 5 MB cell: exit %s, a %d-byte message" % (rc, len(err)))
    return counts, problems


def tally(counts, problems, rc, err, expect, label, out_dir):
    if rc is None:
        counts["crashed"] += 1
        problems.append("hang: %s" % label)
    elif rc < 0 or rc >= 128 or "Sanitizer" in err or "runtime error:" in err:
        counts["crashed"] += 1
        problems.append("crash (exit %s): %s\n    %s" % (rc, label, err.strip()[-300:]))
    elif rc == 0:
        counts["wrongly accepted"] += 1
        problems.append("wrongly accepted: %s" % label)
    elif rc == 2 and any(e in err for e in expect):
        counts["refused clearly"] += 1
    elif rc == 1 and out_dir and failed_run(out_dir) and any(e in err for e in expect):
        counts["refused clearly"] += 1
    else:
        counts["refused without a location"] += 1
        problems.append("exit %s without naming %s: %s\n    %s" % (rc, expect, label,
                                                                   err.strip()[-300:]))


def failed_run(d):
    try:
        with open(os.path.join(d, "meta.json")) as f:
            return json.load(f).get("status") == "failed" and not os.path.exists(
                os.path.join(d, "summary.json"))
    except (OSError, ValueError):
        return False


# ----------------------------------------------------------------------------
# Generated data sets

NUMBER_FORMS = ["1e5", "+1", "-0", "0x10", "1_0", "1.", ".5", "nan", "NaN", "inf", "-inf", "1e308",
                "-1e308", "1e-320", "1e200", "1e154", "-1e300", "1e400", "", "abc", "+-1", "--1",
                "1e", "\u0661", "\uff11", "1,5", "\"1\"", "1 2", "0b1", "1e+5", "-.5e-3",
                "99999999999999999999", "4.9e-324", "1.7976931348623157e308", "\x00", "\t1"]
TASK_FORMS = ["caf\udce9", "\ufeffa", "a\x01", "", " ", "a\u0301", "\u00e1", "x" * 300, "a;b",
              "\"a\"", "a\r", "\udcff\udcfe"]


def generate(rng, tmp, i):
    """A data set and config of case i, and what an acceptance must show: (config, tasks, rows)."""
    problem = rng.choice(["regression", "classification"])
    names = ["t%d" % j for j in range(rng.choice([2, 4, 6]))]
    n = rng.choice([2, 3, 6, 20])
    rows = rows_of(rng, names, n, problem)
    header = list(HEADER)
    op = rng.choice(["number", "number", "number", "task", "shape", "encoding", "gzip", "gzip",
                     "structure", "eol"])
    eol = "\n"
    raw = None
    gz = False
    appended = 0  # rows (of a task of their own) after the end of a gzip stream
    if op == "number":
        for _ in range(rng.choice([1, 1, 2, 5])):
            r = rng.randrange(len(rows))
            rows[r][rng.randrange(1, len(header))] = rng.choice(NUMBER_FORMS)
    elif op == "task":
        # one task renamed, or two given distinct names that are not UTF-8
        pairs = [("caf\udce9", "caf\udce8"), ("\udcff", "\udcfe"), ("a\udc80", "a\udc81")]
        names_now = sorted({row[0] for row in rows})
        new = list(rng.choice(pairs)) if rng.random() < 0.4 else [rng.choice(TASK_FORMS)]
        for old_name, name in zip(names_now, new):
            for row in rows:
                if row[0] == old_name:
                    row[0] = name
    elif op == "shape":
        kind = rng.choice(["extra", "missing", "blank", "dup_header", "quote", "no_rows", "trailing_comma"])
        r = rng.randrange(len(rows))
        if kind == "extra":
            rows[r].append("1")
        elif kind == "missing":
            rows[r].pop()
        elif kind == "blank":
            rows.insert(r, [""])
        elif kind == "dup_header":
            header[2] = "x1"
        elif kind == "quote":
            rows[r][1] = "\"1,2\""
        elif kind == "no_rows":
            rows = []
        else:
            header.append("")
            for row in rows:
                row.append("")
    elif op == "encoding":
        text = csv_text(header, rows)
        raw = rng.choice([("\ufeff" + text).encode(), text.encode("utf-16"),
                          text.encode().replace(b"t1", b"t\xe9"), text.encode() + b"\xff"])
    elif op == "gzip":
        gz = True
        data = csv_text(header, rows).encode()
        comp = gzip.compress(data, mtime=0)
        kind = rng.choice(["ok", "truncate", "flip", "member", "tail", "empty_member"])
        if kind == "truncate":
            comp = comp[:rng.randrange(10, len(comp))]
        elif kind == "flip":
            j = rng.randrange(10, len(comp))
            comp = comp[:j] + bytes([comp[j] ^ 0x55]) + comp[j + 1:]
        elif kind == "member":
            comp += gzip.compress(b"t9,1,2,3,4,5\n", mtime=0)
            appended = 1
        elif kind == "tail":
            comp += b"t9,1,2,3,4,5\n"
            appended = 1
        elif kind == "empty_member":
            comp += gzip.compress(b"", mtime=0)
        raw = comp
    elif op == "structure":
        kind = rng.choice(["one_row", "constant", "one_class", "descriptor_varies", "two_rows"])
        t = rows[0][0]
        mine = [row for row in rows if row[0] == t]
        if kind == "one_row":
            rows = [row for row in rows if row[0] != t] + mine[:1]
        elif kind == "two_rows":
            rows = [row for row in rows if row[0] != t] + mine[:2]
        elif kind == "constant":
            for row in mine:
                row[-1] = "1"
        elif kind == "one_class":
            for row in mine:
                row[-1] = "0"
            mine[0][-1] = "1"
        else:
            mine[1][4] = "9"
    else:
        eol = rng.choice(["\r\n", "\r", "\n\n"])
    if raw is None:
        raw = csv_text(header, rows, eol).encode("utf-8", "surrogateescape")
    d = os.path.join(tmp, "data%04d" % i)
    data = write(os.path.join(d, "data.csv" + (".gz" if gz else "")), raw)
    extra = rng.choice(["", "", "split: {train: 0.5, tune: 0, samples: 0.999}\n".replace("split", "#"),
                        "passes: 3\n", "preprocess: {features: none, target: none}\n"])
    csv_extra = ""
    cfg = write(os.path.join(d, "config.yaml"), config_text(data, problem, extra, csv_extra))
    tasks = len({row[0] for row in rows if row != [""]}) + appended
    samples = len([row for row in rows if row != [""]]) + appended
    return cfg, data, tasks, samples, op


def nan_in_run(d):
    path = os.path.join(d, "supervised.csv")
    if os.path.exists(path):
        with open(path) as f:
            for line in f:
                cell = line.rstrip("\n").split(",")[-1].strip().lower()
                if cell in NAN_WORDS or cell.lstrip("+-") in ("nan", "inf", "infinity"):
                    return "supervised.csv: " + line.strip()
    with open(os.path.join(d, "summary.json")) as f:
        summary = json.load(f)
    # A statistic may be null where it is undefined (the se of one trial),
    # never a mean or a per-trial value (docs/results.md).
    def walk(v, where):
        if isinstance(v, dict):
            for k, x in v.items():
                if k == "mean" and x is None:
                    return where + ".mean is null"
                if k == "values" and isinstance(x, list) and None in x:
                    return where + ".values holds null"
                bad = walk(x, where + "." + k)
                if bad:
                    return bad
        elif isinstance(v, list):
            for i, x in enumerate(v):
                bad = walk(x, "%s[%d]" % (where, i))
                if bad:
                    return bad
        return None
    bad = walk(summary, "summary.json")
    return bad


def run_data(tadell, tmp, timeout, n, seed):
    counts = {"data tried": 0, "data accepted": 0, "data rejected clearly": 0,
              "data rejected without a location": 0, "data silently changed": 0, "data nan": 0,
              "data crashed": 0}
    problems = []
    rng = random.Random(seed)
    for i in range(n):
        cfg, data, tasks, samples, op = generate(rng, tmp, i)
        out = os.path.join(os.path.dirname(cfg), "run")
        counts["data tried"] += 1
        rc, err, _ = _run(tadell, ["run", cfg, "--out", out, "--threads", "2"], timeout, tmp)
        label = "data case %d (%s)" % (i, op)
        if rc is None or rc < 0 or rc >= 128 or "Sanitizer" in err or "runtime error:" in err:
            counts["data crashed"] += 1
            problems.append("crash/hang (exit %s): %s\n    %s" % (rc, label, err.strip()[-300:]))
        elif rc == 2:
            if data in err or cfg in err:
                counts["data rejected clearly"] += 1
            else:
                counts["data rejected without a location"] += 1
                problems.append("rejected without the file: %s\n    %s" % (label, err.strip()[-300:]))
        elif rc == 1:
            if failed_run(out) and len(err.strip()) > 0:
                counts["data rejected clearly"] += 1
            else:
                counts["data rejected without a location"] += 1
                problems.append("exit 1, run not marked failed: %s\n    %s" % (label, err.strip()[-300:]))
        elif rc == 0:
            counts["data accepted"] += 1
            bad = nan_in_run(out)
            with open(os.path.join(out, "summary.json")) as f:
                got = json.load(f).get("data", {})
            if (got.get("tasks"), got.get("samples")) != (tasks, samples) and op in ("gzip", "task", "encoding"):
                counts["data silently changed"] += 1
                problems.append("data changed: %s: read %s tasks, %s samples; written %d, %d"
                                % (label, got.get("tasks"), got.get("samples"), tasks, samples))
            elif bad:
                counts["data nan"] += 1
                problems.append("nan in a completed run: %s\n    %s" % (label, bad))
        else:
            counts["data crashed"] += 1
            problems.append("exit %s: %s" % (rc, label))
        shutil.rmtree(os.path.dirname(cfg), ignore_errors=True)
    return counts, problems


# ----------------------------------------------------------------------------
# SIGINT latency

def run_sigint(tadell, repo, tmp, limit):
    counts = {"sigint tried": 1, "sigint late": 0}
    out = os.path.join(tmp, "sigint_run")
    # Each presentation a few ms (30 features, k 8: a 248-square basis system),
    # the stream of 40000 presentations minutes long.
    args = [tadell, "run", smoke_like_supervised(repo), "trials=1", "data.synthetic.tasks=40",
            "data.synthetic.samples=40", "data.synthetic.features=30", "passes=2000",
            "methods=[ella, tadell]",
            "experiments=[learning]", "stream_order=data", "--out", out, "--threads", "1"]
    p = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    # wait until the run is under way (its meta.json says running), then a little longer
    start = time.time()
    while time.time() - start < 30 and p.poll() is None:
        try:
            with open(os.path.join(out, "meta.json")) as f:
                if json.load(f).get("status") == "running":
                    break
        except (OSError, ValueError):
            pass
        time.sleep(0.05)
    time.sleep(1.5)
    problems = []
    if p.poll() is not None:
        counts["sigint late"] += 1
        return counts, ["sigint: the run ended (exit %s) before the signal" % p.returncode], None
    t0 = time.time()
    p.send_signal(signal.SIGINT)
    try:
        p.wait(timeout=60)
    except subprocess.TimeoutExpired:
        p.kill()
        p.wait()
    latency = time.time() - t0
    status = None
    try:
        with open(os.path.join(out, "meta.json")) as f:
            status = json.load(f).get("status")
    except (OSError, ValueError):
        pass
    if latency > limit or status != "interrupted":
        counts["sigint late"] += 1
        problems.append("sigint: stopped after %.2f s (limit %g s), status %s" % (latency, limit, status))
    return counts, problems, latency


def run_supervised(tadell, repo, tmp, timeout, data_cases, seed, sigint_limit):
    tadell, repo = os.path.abspath(tadell), os.path.abspath(repo)
    work = os.path.join(tmp, "supervised")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    counts, problems = run_fixed(tadell, repo, work, timeout)
    c, p = run_data(tadell, work, timeout, data_cases, seed)
    counts.update(c)
    problems += p
    c, p, latency = run_sigint(tadell, repo, work, sigint_limit)
    counts.update(c)
    problems += p
    if latency is not None:
        print("sigint latency: %.3f s" % latency)
    return counts, problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("tadell")
    ap.add_argument("repo")
    ap.add_argument("--data-cases", type=int, default=60)
    ap.add_argument("--seed", type=int, default=14)
    ap.add_argument("--timeout", type=float, default=60.0)
    ap.add_argument("--sigint-limit", type=float, default=0.5)
    ap.add_argument("--keep")
    args = ap.parse_args()
    tmp = args.keep or tempfile.mkdtemp(prefix="tadell-fuzz-supervised-")
    try:
        counts, problems = run_supervised(args.tadell, args.repo, tmp, args.timeout, args.data_cases,
                                          args.seed, args.sigint_limit)
    finally:
        if not args.keep:
            shutil.rmtree(tmp, ignore_errors=True)
    for p in problems:
        print(p)
    print("supervised cases: " + ", ".join("%s %d" % (k, v) for k, v in counts.items()))
    return 1 if sum(counts.get(k, 0) for k in HARD + UNLOCATED) else 0


if __name__ == "__main__":
    sys.exit(main())
