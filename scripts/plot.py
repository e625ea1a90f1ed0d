#!/usr/bin/env python3
"""Figures from tadell results directories (their summary.json and meta.json).

One run (RESULTS_DIR holds summary.json), into --out (default RESULTS_DIR/plots):

  learning.png         Figure 1: PG from each method's policy on the training tasks
  warm_start.png       Figures 3b-d / 4: PG from each zero-shot policy on the test tasks
  zero_shot.png        Figure 3a: zero-shot jumpstart over theta_init per method
  runtime.png          Figure 2: CPU time per task against the number of tasks
  feature_subsets.png  Figure 5: zero-shot reward with each subset of descriptor features
  train_tasks.png      Figure 6: zero-shot reward against the number of training tasks
  policies.png         Figure 7: the first two parameters of every learned policy

Several runs (RESULTS_DIR holds no summary.json but subdirectories that do,
e.g. results/paper/{sm,cartpole,bicycle,quadrotor,runtime}): each run's
figures into OUT/<sub>/, and the paper's figures, one panel per domain, into
OUT (default RESULTS_DIR/plots): fig1_learning, fig2_runtime, fig3a_zero_shot,
fig3_warm_start (every domain but the quadrotor), fig4_quadrotor_warm_start,
fig5_feature_subsets, fig6_train_tasks, fig7_policies (.png).

Statistics (SPEC section 5): the across-trial mean and standard error of the
per-trial task means, as summary.json holds them (the runtime: meta.json);
policies.csv[.gz] gives the points of Figure 7. Each figure is drawn only
when its data is there. The same colour marks a method in every figure.
The drawing is tadell_results.figures.

usage: plot.py RESULTS_DIR [--out DIR]
"""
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


def write(items, out, written):
    os.makedirs(out, exist_ok=True)
    for stem, fig in items:
        path = os.path.join(out, stem + ".png")
        figures.save(fig, path)
        written.append(path)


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


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("results_dir")
    ap.add_argument("--out", help="output directory (default: RESULTS_DIR/plots)")
    args = ap.parse_args()
    d = args.results_dir
    if not os.path.isdir(d):
        print("plot.py: %s: no such directory" % d, file=sys.stderr)
        return 2
    out = args.out or os.path.join(d, "plots")
    written = []
    if is_run_dir(d):
        write(figures.run_figures(figures.run_data(RunDir(d))), out, written)
    else:
        subs = run_subdirs(d)
        if not subs:
            sys.exit("plot.py: %s holds no summary.json, nor do its subdirectories" % d)
        runs = sorted((figures.run_data(RunDir(s)) for s in subs), key=figures.RunData.order)
        for r in runs:
            write(figures.run_figures(r), os.path.join(out, r.basename), written)
        write(figures.paper_figures(runs), out, written)
    drop_stale(out, written)
    for p in written:
        print(p)
    if not written:
        print("plot.py: no figure has data in %s" % d)
    return 0


if __name__ == "__main__":
    sys.exit(main())
