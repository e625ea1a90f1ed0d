"""tadell_results.figures and scripts/plot.py: what is drawn is summary.json's.

The data is read back from the matplotlib Axes of each figure (line y-data,
band vertices, bar heights), not only checked for a PNG. The figures use no
field that results/paper's summaries lack (auc cells, per-trial values and
the added paired tests are the claim table's), so PaperFiguresTest reads
results/paper as it is.
"""
import csv
import gzip
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
from collections import defaultdict

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "scripts"))

try:
    import numpy as np
    from matplotlib.colors import to_rgb
    from tadell_results import figures
except ImportError:  # numpy or matplotlib missing: every test here is skipped
    figures = None

from tadell_results.io import RunDir  # noqa: E402

PAPER = os.path.join(REPO, "results", "paper")
SMOKE = os.environ.get("TADELL_SMOKE_DIR")
RUN_FIGURES = ["learning", "warm_start", "zero_shot", "runtime", "feature_subsets", "train_tasks", "policies"]
PAPER_FIGURES = ["fig1_learning", "fig2_runtime", "fig3a_zero_shot", "fig3_warm_start", "fig4_quadrotor_warm_start",
                 "fig5_feature_subsets", "fig6_train_tasks", "fig7_policies"]


def by_gid(artists):
    return {a.get_gid(): a for a in artists if a.get_gid()}


@unittest.skipIf(figures is None, "needs numpy and matplotlib")
class PaperFiguresTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.runs = {d: RunDir(os.path.join(PAPER, d)) for d in ("sm", "cartpole", "bicycle", "quadrotor", "runtime")}
        cls.data = sorted((figures.run_data(r) for r in cls.runs.values()), key=figures.RunData.order)

    def figure(self, domain, stem):
        data = [d for d in self.data if d.basename == domain][0]
        return dict(figures.run_figures(data))[stem]

    def test_curves_are_the_summary_means(self):
        for domain in ("sm", "quadrotor"):
            for phase in ("learning", "warm_start"):
                ax = self.figure(domain, phase).axes[0]
                lines = by_gid(ax.lines)
                curves = self.runs[domain].summary.phase(phase)
                self.assertEqual(set(lines), set(curves), (domain, phase))  # lqr: a horizontal line
                for method, line in lines.items():
                    c = curves[method]
                    if method == "lqr":
                        self.assertEqual(list(line.get_ydata()), [c.first.mean] * 2)
                        continue
                    self.assertEqual(list(line.get_ydata()), c.mean, (domain, phase, method))
                    self.assertEqual(list(line.get_xdata()), list(range(c.iterations + 1)))

    def test_bands_are_mean_plus_minus_se(self):
        ax = self.figure("cartpole", "learning").axes[0]
        c = self.runs["cartpole"].summary.curve("learning", "tadell")
        band = [p for p in ax.collections if np.allclose(p.get_facecolor()[0][:3], to_rgb(figures.colour("tadell")))][0]
        ys = band.get_paths()[0].vertices[:, 1]
        for i in (0, 15, 30):
            self.assertTrue(np.any(np.isclose(ys, c.mean[i] + c.se[i], rtol=0, atol=1e-12)))
            self.assertTrue(np.any(np.isclose(ys, c.mean[i] - c.se[i], rtol=0, atol=1e-12)))

    def test_zero_shot_bars_are_the_summary_jumpstarts(self):
        ax = self.figure("cartpole", "zero_shot").axes[0]
        bars = by_gid(ax.patches)
        zs = self.runs["cartpole"].summary.zero_shot("jumpstart")
        self.assertEqual(set(bars), set(zs) - {"pg"})  # pg is theta_init: the zero line
        for m, bar in bars.items():
            self.assertEqual(bar.get_height(), zs[m].mean)

    def test_studies_are_the_summary_means(self):
        ax = self.figure("sm", "train_tasks").axes[0]
        lines = by_gid(ax.lines)
        st = self.runs["sm"].summary.study("train_tasks")
        for m in ("tadell", "tademtl"):
            self.assertEqual(list(lines[m].get_ydata()), [st[n][m].mean for n in ("10", "20", "30", "40")])
        self.assertEqual(lines["theta_init"].get_ydata()[0], self.runs["sm"].summary.zero_shot()["pg"].mean)

    def test_runtime_is_meta_json(self):
        fig = dict(figures.paper_figures(self.data))["fig2_runtime"]
        rt = self.runs["runtime"].runtime
        per_task, total = (by_gid(ax.lines) for ax in fig.axes[:2])
        for m in ("tadell", "sinapov"):
            ns = sorted(rt.per_task[m])
            self.assertEqual(list(per_task[m].get_xdata()), ns)
            self.assertEqual(list(per_task[m].get_ydata()), [rt.per_task[m][n].mean for n in ns])
            self.assertEqual(list(total[m].get_ydata()), [n * rt.per_task[m][n].mean for n in ns])

    def test_curve_against_the_csv(self):
        # Independent of summary.json: the across-trial mean of the per-trial
        # task means of curves.csv.gz.
        acc = defaultdict(lambda: defaultdict(list))
        with gzip.open(os.path.join(PAPER, "bicycle", "curves.csv.gz"), "rt", newline="") as f:
            for r in csv.DictReader(f):
                if r["phase"] == "warm_start" and r["method"] == "tadell":
                    acc[int(r["iteration"])][int(r["trial"])].append(float(r["reward"]))
        want = [math.fsum(math.fsum(v) / len(v) for v in acc[i].values()) / len(acc[i]) for i in sorted(acc)]
        got = by_gid(self.figure("bicycle", "warm_start").axes[0].lines)["tadell"].get_ydata()
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=0)

    def test_every_paper_figure(self):
        self.assertEqual([stem for stem, _ in figures.paper_figures(self.data)], PAPER_FIGURES)
        fig1 = dict(figures.paper_figures(self.data))["fig1_learning"]
        self.assertEqual([ax.get_title() for ax in fig1.axes], ["Spring-mass-damper", "Cart-pole", "Bicycle",
                                                                "Quadrotor"])


@unittest.skipIf(figures is None, "needs numpy and matplotlib")
@unittest.skipUnless(SMOKE, "TADELL_SMOKE_DIR is not set")
class SmokeFiguresTest(unittest.TestCase):
    def test_every_figure_of_a_smoke_run(self):
        run = RunDir(SMOKE)
        figs = dict(figures.run_figures(figures.run_data(run)))
        self.assertEqual(list(figs), RUN_FIGURES)
        lines = by_gid(figs["learning"].axes[0].lines)
        self.assertEqual(list(lines["tadell"].get_ydata()), run.summary.curve("learning", "tadell").mean)
        points = figs["policies"].axes[0].collections
        n_rows = len(run.rows("policies"))
        self.assertEqual(sum(len(p.get_offsets()) for p in points), n_rows)

    def test_study_bars_are_the_summary_means(self):
        # Figure 5's bars: studies.feature_subsets.<subset>.<method>.reward
        # means, which are the across-trial means of studies.csv's per-trial
        # task means (computed here independently).
        run = RunDir(SMOKE)
        ax = dict(figures.run_figures(figures.run_data(run)))["feature_subsets"].axes[0]
        st = run.summary.study("feature_subsets")
        variants = figures.feature_order(sorted(st))
        acc = defaultdict(lambda: defaultdict(list))
        with open(os.path.join(SMOKE, "studies.csv"), newline="") as f:
            for r in csv.DictReader(f):
                if r["study"] == "feature_subsets":
                    acc[(r["variant"], r["method"])][int(r["trial"])].append(float(r["reward"]))
        for method in ("tadell", "tademtl"):
            bars = [p for p in ax.patches if p.get_gid() == method]
            self.assertEqual([b.get_height() for b in bars], [st[v][method].mean for v in variants])
            want = [math.fsum(math.fsum(v) / len(v) for v in acc[(var, method)].values()) / len(acc[(var, method)])
                    for var in variants]
            np.testing.assert_allclose([b.get_height() for b in bars], want, rtol=1e-12, atol=0)

    def test_plot_cli(self):
        out = tempfile.mkdtemp(prefix="tadell-plot-test-")
        self.addCleanup(shutil.rmtree, out)
        env = dict(os.environ, MPLCONFIGDIR=os.path.join(out, "mpl"))
        p = subprocess.run([sys.executable, os.path.join(REPO, "scripts", "plot.py"), SMOKE, "--out", out],
                           capture_output=True, text=True, env=env)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(p.stdout.split(), [os.path.join(out, s + ".png") for s in RUN_FIGURES])
        for s in RUN_FIGURES:
            with open(os.path.join(out, s + ".png"), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")


if __name__ == "__main__":
    unittest.main()
