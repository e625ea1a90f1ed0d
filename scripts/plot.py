#!/usr/bin/env python3
"""Figures from tadell results directories (their summary.json and meta.json).

One run (RESULTS_DIR holds summary.json), into --out (default RESULTS_DIR/plots):

  learning         Figure 1: PG from each method's policy on the training tasks
  warm_start       Figures 3b-d / 4: PG from each zero-shot policy on the test tasks
  zero_shot        Figure 3a: zero-shot jumpstart over theta_init per method
  runtime          Figure 2: CPU time per task against the number of tasks
  feature_subsets  Figure 5: zero-shot jumpstart with each subset of descriptor features
  train_tasks      Figure 6: zero-shot reward against the number of training tasks
  policies         Figure 7: two parameters (--params) of every learned policy

A directory of runs (RESULTS_DIR holds no summary.json but subdirectories
that do, e.g. results/paper/{sm,cartpole,bicycle,quadrotor,runtime}): each
run's figures into OUT/<sub>/, and the paper's figures, one panel per domain,
into OUT (default RESULTS_DIR/plots): fig1_learning, fig2_runtime,
fig3a_zero_shot, fig3_warm_start (every domain but the quadrotor),
fig4_quadrotor_warm_start, fig5_feature_subsets, fig6_train_tasks,
fig7_policies.

Several RESULTS_DIRs (all runs, or all directories of runs; --out required):
overlaid in one set of figures, labelled by directory; a method keeps its
colour, each directory gets a line style or marker (Figure 7: a panel per
directory). Directories of runs are matched by subdirectory name.

Statistics: summary.json's means and, as bands or error bars, its 95%
bootstrap intervals where it holds them (learning curves, warm starts,
zero-shot jumpstarts), else the mean ± its standard error (the studies; the
runtime's from meta.json); --interval se draws mean ± s.e. everywhere. None
is computed here; with fewer than 2 trials no interval is drawn. Every
figure states its number of trials and what its intervals are.
policies.csv[.gz] gives the points of Figure 7. Each figure is drawn only
when its data is there; figures this script wrote into OUT before that were
not rewritten now are removed (OUT/.plot-manifest lists them). The drawing is
tadell_results.figures.

usage: plot.py RESULTS_DIR [RESULTS_DIR ...] [--out DIR] [--format png|pdf|svg[,...]]
               [--params I,J] [--interval ci|se]
"""
import json
import os
import sys


def _reexec_with_system_python():
    """numpy and matplotlib come from Debian (python3-numpy, python3-matplotlib),
    which /usr/bin/python3 sees; the python3 first on PATH may be another one."""
    if os.path.realpath(sys.executable) != os.path.realpath("/usr/bin/python3") and \
            os.path.exists("/usr/bin/python3") and not os.environ.get("TADELL_PLOT_REEXEC"):
        os.environ["TADELL_PLOT_REEXEC"] = "1"
        os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
    sys.exit("plot.py needs numpy and matplotlib: apt-get install python3-numpy python3-matplotlib")


try:
    import numpy  # noqa: F401
    import matplotlib  # noqa: F401
except ImportError:
    _reexec_with_system_python()

import argparse

from tadell_results import figures
from tadell_results.io import RunDir, is_run_dir, run_subdirs


def write(items, out, formats, written):
    os.makedirs(out, exist_ok=True)
    for stem, fig in items:
        for fmt in formats:
            path = os.path.join(out, "%s.%s" % (stem, fmt))
            figures.save(fig, path)
            written.append(path)


def formats_arg(text):
    """--format: png, pdf or svg, or several joined by commas (png,pdf)."""
    out = []
    for f in text.split(","):
        f = f.strip().lower()
        if f not in figures.FORMATS:
            raise argparse.ArgumentTypeError("%r is not one of %s" % (f, ", ".join(figures.FORMATS)))
        if f not in out:
            out.append(f)
    return out


def params_arg(text):
    """--params I,J: two policy parameters of Figure 7, each a 0-based index
    among the theta_ columns of policies.csv or a column name."""
    parts = [p.strip() for p in text.split(",")]
    if len(parts) != 2 or not all(parts):
        raise argparse.ArgumentTypeError("%r is not two parameters I,J" % text)
    out = []
    for p in parts:
        if p.lstrip("-").isdigit():
            if int(p) < 0:
                raise argparse.ArgumentTypeError("%r: an index is 0 or more" % p)
            out.append(int(p))
        else:
            out.append(p)
    if out[0] == out[1]:
        raise argparse.ArgumentTypeError("%r names one parameter twice" % text)
    return tuple(out)


def dir_labels(dirs):
    """A label per directory: the shortest trailing parts of its path that
    tell it from the others (results/paper, results/new -> paper, new); a
    directory given twice is numbered by its place (sm (1), sm (2))."""
    parts = [os.path.normpath(os.path.abspath(d)).split(os.sep) for d in dirs]
    distinct = sorted({tuple(p) for p in parts})
    k = 1
    while k < max(len(p) for p in distinct) and len({p[-k:] for p in distinct}) < len(distinct):
        k += 1
    labels = ["/".join(p[-k:]) for p in parts]
    return [lab if labels.count(lab) == 1 else "%s (%d)" % (lab, i + 1) for i, lab in enumerate(labels)]


MANIFEST = ".plot-manifest"


def drop_stale(out, written):
    """Removes the figures an earlier plot.py wrote into `out` (listed in its
    manifest) that this one did not rewrite, so figures of an older run never
    sit beside a new run's; files plot.py did not write are never touched."""
    path = os.path.join(out, MANIFEST)
    now = sorted(os.path.relpath(p, out) for p in written)
    try:
        with open(path) as f:
            before = [line.strip() for line in f if line.strip()]
    except OSError:
        before = []
    for rel in before:
        if rel not in now and not rel.startswith("..") and not os.path.isabs(rel):
            try:
                os.remove(os.path.join(out, rel))
                print("plot.py: removed stale %s" % os.path.join(out, rel))
            except OSError:
                pass
    if now:
        with open(path, "w") as f:
            f.write("".join(r + "\n" for r in now))


def fail(message):
    print("plot.py: " + message, file=sys.stderr)
    return 2


def supervised_run(d: str) -> bool:
    """A run of the supervised family: its summary.json says so."""
    path = os.path.join(d, "summary.json")
    try:
        with open(path) as f:
            return json.load(f).get("family") == "supervised"
    except (OSError, ValueError, AttributeError):
        return False


def main() -> int:
    ap = argparse.ArgumentParser(prog="plot.py", description=__doc__.split("\n")[0])
    ap.add_argument("results_dirs", nargs="+", metavar="RESULTS_DIR",
                    help="a run directory or a directory of runs; several are overlaid")
    ap.add_argument("--out", help="output directory (default: RESULTS_DIR/plots; required with several)")
    ap.add_argument("--format", type=formats_arg, default=["png"], metavar="png|pdf|svg",
                    help="file format, or several joined by commas (default: png)")
    ap.add_argument("--params", type=params_arg, default=figures.DEFAULT_PARAMS, metavar="I,J",
                    help="Figure 7's two policy parameters: 0-based indices among the theta_ columns of "
                         "policies.csv, or their names (default: 0,1)")
    ap.add_argument("--interval", choices=[figures.CI, figures.SE], default=figures.CI,
                    help="ci: summary.json's 95%% bootstrap interval where it holds one, else mean +- s.e.; "
                         "se: mean +- s.e. everywhere (default: ci)")
    args = ap.parse_args()
    dirs = args.results_dirs
    for d in dirs:
        if not os.path.isdir(d):
            return fail("%s: no such directory" % d)
    if len(dirs) > 1 and not args.out:
        return fail("several RESULTS_DIRs are drawn into one set of figures: give --out")
    runs = [is_run_dir(d) for d in dirs]
    if any(runs) and not all(runs):
        return fail("give run directories (with summary.json) or directories of runs, not both: %s" %
                    ", ".join(d for d, r in zip(dirs, runs) if not r))
    for d in dirs:
        if supervised_run(d):
            return fail("%s is a supervised run (family: supervised): its figures are drawn by "
                        "scripts/supervised_report.py (docs/supervised.md)" % d)
    out = args.out or os.path.join(dirs[0], "plots")
    sources = [figures.Source(lab, i) for i, lab in enumerate(dir_labels(dirs) if len(dirs) > 1 else [""])]

    def load(path):
        r = figures.run_data(RunDir(path), args.params, args.interval)
        for w in r.warnings:
            print("plot.py: " + w, file=sys.stderr)
        return r

    written = []
    if all(runs):
        group = figures.Group(tuple((s, load(d)) for s, d in zip(sources, dirs)))
        write(figures.run_figures(group), out, args.format, written)
    else:
        by_name = {}  # subdirectory name -> [(source, run)], in the order of the directories
        for s, d in zip(sources, dirs):
            subs = run_subdirs(d)
            if not subs:
                sys.exit("plot.py: %s holds no summary.json, nor do its subdirectories" % d)
            for sub in subs:
                by_name.setdefault(os.path.basename(sub), []).append((s, load(sub)))
        groups = sorted((figures.Group(tuple(m)) for m in by_name.values()), key=figures.Group.order)
        for g in groups:
            write(figures.run_figures(g), os.path.join(out, g.basename), args.format, written)
        write(figures.paper_figures(groups), out, args.format, written)
    drop_stale(out, written)
    for p in written:
        print(p)
    if not written:
        print("plot.py: no figure has data in %s" % ", ".join(dirs))
    return 0


if __name__ == "__main__":
    sys.exit(main())
