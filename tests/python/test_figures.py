"""tadell_results.figures and scripts/plot.py: what is drawn is summary.json's.

The data is read back from the matplotlib Axes of each figure (line x- and
y-data, band vertices, error-bar segments, scatter offsets), not only checked
for a PNG: a method's line or points carry gid = the method (with several
runs, "<directory label>:<method>"), its band gid + "/band", its error bars
gid + "/interval". The means must equal summary.json's exactly (as floats).
The figures use no field that results/paper's summaries lack, so
PaperFiguresTest reads results/paper as it is; SyntheticRunTest builds small
run directories of its own (one trial; two runs to overlay).
"""
import csv
import gzip
import importlib.util
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
from collections import defaultdict

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPTS = os.path.join(REPO, "scripts")
sys.path.insert(0, SCRIPTS)

try:
    import numpy as np
    from matplotlib.collections import LineCollection, PolyCollection
    from matplotlib.colors import to_hex
    from tadell_results import figures
except ImportError:  # numpy or matplotlib missing: every test here is skipped
    figures = None

from tadell_results.io import RunDir  # noqa: E402

PAPER = os.path.join(REPO, "results", "paper")
SMOKE = os.environ.get("TADELL_SMOKE_DIR")
RUN_FIGURES = ["learning", "warm_start", "zero_shot", "runtime", "feature_subsets", "train_tasks", "policies"]
PAPER_FIGURES = ["fig1_learning", "fig2_runtime", "fig3a_zero_shot", "fig3_warm_start", "fig4_quadrotor_warm_start",
                 "fig5_feature_subsets", "fig6_train_tasks", "fig7_policies"]
DOMAINS = ("sm", "cartpole", "bicycle", "quadrotor")


def by_gid(artists):
    """Artists by gid, leaving out the caps of error bars (gid .../interval)."""
    return {a.get_gid(): a for a in artists if a.get_gid() and not a.get_gid().endswith("/interval")}


def intervals(ax, gid):
    """(x, lo, hi) of every error bar drawn for gid, in the order drawn."""
    out = []
    for c in ax.collections:
        if isinstance(c, LineCollection) and c.get_gid() == gid + "/interval":
            for seg in c.get_segments():
                out.append((seg[0][0], seg[0][1], seg[1][1]))
    return out


def band(ax, gid):
    """The vertices (x, y) of the band drawn for gid, or None."""
    for c in ax.collections:
        if isinstance(c, PolyCollection) and c.get_gid() == gid + "/band":
            return c.get_paths()[0].vertices
    return None


def texts(fig):
    """Every title of the figure, as one string."""
    parts = [fig._suptitle.get_text()] if fig._suptitle else []
    parts += [ax.get_title() for ax in fig.axes]
    return "\n".join(parts)


def load_plot():
    spec = importlib.util.spec_from_file_location("tadell_plot_script", os.path.join(SCRIPTS, "plot.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def run_plot(*args):
    env = dict(os.environ, MPLCONFIGDIR=os.environ.get("MPLCONFIGDIR", tempfile.gettempdir()))
    return subprocess.run([sys.executable, os.path.join(SCRIPTS, "plot.py")] + list(args),
                          capture_output=True, text=True, env=env, timeout=300)


@unittest.skipIf(figures is None, "needs numpy and matplotlib")
class PaperFiguresTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.runs = {d: RunDir(os.path.join(PAPER, d)) for d in DOMAINS + ("runtime",)}
        cls.data = sorted((figures.run_data(r) for r in cls.runs.values()), key=figures.RunData.order)
        cls.paper = dict(figures.paper_figures(cls.data))
        cls.per_run = {d.basename: dict(figures.run_figures(d)) for d in cls.data}

    def figure(self, domain, stem):
        return self.per_run[domain][stem]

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

    def test_paper_panels_are_the_summary_means(self):
        fig = self.paper["fig1_learning"]
        for ax, domain in zip(fig.axes, DOMAINS):
            c = self.runs[domain].summary.curve("learning", "tadell")
            self.assertEqual(list(by_gid(ax.lines)["tadell"].get_ydata()), c.mean, domain)
        ax = self.paper["fig4_quadrotor_warm_start"].axes[0]
        c = self.runs["quadrotor"].summary.curve("warm_start", "pg")
        self.assertEqual(list(by_gid(ax.lines)["pg"].get_xdata()), list(range(101)))
        self.assertEqual(list(by_gid(ax.lines)["pg"].get_ydata()), c.mean)

    def test_bands_are_the_bootstrap_intervals(self):
        ax = self.figure("cartpole", "learning").axes[0]
        c = self.runs["cartpole"].summary.curve("learning", "tadell")
        v = band(ax, "tadell")
        for i in (0, 15, 30):
            at = v[v[:, 0] == i][:, 1]
            self.assertIn(c.ci_lo[i], list(at))
            self.assertIn(c.ci_hi[i], list(at))
        self.assertIn("95% bootstrap interval of the mean", texts(self.figure("cartpole", "learning")))

    def test_interval_se_draws_mean_plus_minus_se(self):
        data = figures.run_data(self.runs["cartpole"], interval=figures.SE)
        fig = dict(figures.run_figures(data))["learning"]
        c = self.runs["cartpole"].summary.curve("learning", "tadell")
        v = band(fig.axes[0], "tadell")
        for i in (0, 15, 30):
            at = v[v[:, 0] == i][:, 1]
            self.assertIn(c.mean[i] + c.se[i], list(at))
            self.assertIn(c.mean[i] - c.se[i], list(at))
        self.assertIn("mean ± 1 s.e.", texts(fig))
        self.assertNotIn("bootstrap", texts(fig))

    def test_fig3a_a_panel_per_domain_with_points_and_intervals(self):
        fig = self.paper["fig3a_zero_shot"]
        self.assertEqual([ax.get_title() for ax in fig.axes], [figures.DOMAIN_TITLES[d] for d in DOMAINS])
        ylims = [ax.get_ylim() for ax in fig.axes]
        self.assertEqual(len(set(ylims)), 4)  # each domain its own y scale
        for ax, domain in zip(fig.axes, DOMAINS):
            points = by_gid(ax.lines)
            zs = self.runs[domain].summary.zero_shot("jumpstart")
            self.assertEqual(set(points), (set(zs) - {"pg"}) | {"theta_init"}, domain)  # pg is theta_init: 0
            self.assertEqual(list(points["theta_init"].get_ydata()), [0, 0])
            for m, cell in zs.items():
                if m == "pg":
                    continue
                self.assertEqual(list(points[m].get_ydata()), [cell.mean], (domain, m))
                (x, lo, hi), = intervals(ax, m)
                self.assertEqual(x, points[m].get_xdata()[0])
                self.assertEqual((lo, hi), cell.ci, (domain, m))

    def test_fig5_jumpstart_points_with_se(self):
        ax = self.paper["fig5_feature_subsets"].axes[0]
        self.assertEqual(len(ax.patches), 0)  # points, no bars
        st = self.runs["sm"].summary.study("feature_subsets", "jumpstart")
        variants = figures.feature_order(sorted(st))
        self.assertEqual([t.get_text() for t in ax.get_xticklabels()],
                         ["{%s}" % v.replace("+", ", ") for v in variants])
        for m in ("tadell", "tademtl"):
            line = by_gid(ax.lines)[m]
            self.assertEqual(list(line.get_ydata()), [st[v][m].mean for v in variants])
            got = intervals(ax, m)
            self.assertEqual([x for x, _, _ in got], list(line.get_xdata()))
            self.assertEqual([(lo, hi) for _, lo, hi in got],
                             [(st[v][m].mean - st[v][m].se, st[v][m].mean + st[v][m].se) for v in variants])
        self.assertIn("mean ± 1 s.e.", texts(self.paper["fig5_feature_subsets"]))

    def test_studies_are_the_summary_means(self):
        ax = self.figure("sm", "train_tasks").axes[0]
        lines = by_gid(ax.lines)
        st = self.runs["sm"].summary.study("train_tasks")
        ns = [10, 20, 30, 40]
        self.assertEqual(list(ax.get_xticks()), ns)  # ticks exactly at the numbers of tasks
        for m in ("tadell", "tademtl"):
            self.assertEqual(list(lines[m].get_ydata()), [st[str(n)][m].mean for n in ns])
            # set side by side by less than a task, so that equal means keep their error bars apart
            np.testing.assert_allclose(lines[m].get_xdata(), ns, rtol=0, atol=1.0)
        self.assertNotEqual(list(lines["tadell"].get_xdata()), list(lines["tademtl"].get_xdata()))
        self.assertEqual(lines["theta_init"].get_ydata()[0], self.runs["sm"].summary.zero_shot()["pg"].mean)

    def test_runtime_is_meta_json(self):
        fig = self.paper["fig2_runtime"]
        rt = self.runs["runtime"].runtime
        per_task, total = (by_gid(ax.lines) for ax in fig.axes[:2])
        for ax in fig.axes[:2]:
            self.assertEqual(list(ax.get_xticks()), [5, 10, 20, 30, 40])
        for m in ("tadell", "sinapov"):
            ns = sorted(rt.per_task[m])
            self.assertEqual(list(per_task[m].get_xdata()), ns)
            self.assertEqual(list(per_task[m].get_ydata()), [rt.per_task[m][n].mean for n in ns])
            self.assertEqual(list(total[m].get_ydata()), [n * rt.per_task[m][n].mean for n in ns])
            self.assertEqual([(lo, hi) for _, lo, hi in intervals(fig.axes[0], m)],
                             [(rt.per_task[m][n].mean - rt.per_task[m][n].se,
                               rt.per_task[m][n].mean + rt.per_task[m][n].se) for n in ns])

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
        self.assertEqual(list(self.paper), PAPER_FIGURES)
        fig1 = self.paper["fig1_learning"]
        self.assertEqual([ax.get_title() for ax in fig1.axes], ["Spring-mass-damper", "Cart-pole", "Bicycle",
                                                                "Quadrotor"])

    def test_every_figure_states_n_and_its_intervals(self):
        figs = [(s, f) for s, f in self.paper.items()]
        figs += [("%s/%s" % (d, s), f) for d, by_stem in self.per_run.items() for s, f in by_stem.items()]
        for stem, fig in figs:
            t = texts(fig)
            self.assertIn("7 trials", t, stem)
            if stem.endswith("policies"):
                continue
            self.assertTrue("95% bootstrap interval of the mean" in t or "mean ± 1 s.e." in t, stem)

    def test_x_ticks_at_the_data(self):
        for stem in ("fig1_learning", "fig3_warm_start", "fig4_quadrotor_warm_start"):
            for ax in self.paper[stem].axes:
                last = max(max(line.get_xdata()) for line in ax.lines if line.get_gid() != "lqr")
                self.assertEqual(ax.get_xlim(), (0, last), stem)
                ticks = ax.get_xticks()
                self.assertTrue(all(float(t).is_integer() for t in ticks), stem)

    def test_reference_lines_beneath_the_curves(self):
        references = {"fig1_learning": "lqr", "fig3_warm_start": "lqr", "fig6_train_tasks": "theta_init",
                      "fig3a_zero_shot": "theta_init", "fig5_feature_subsets": "theta_init"}  # in 3a, lqr is a point
        for stem, ref in references.items():
            for ax in self.paper[stem].axes:
                refs = [a for a in ax.lines if a.get_gid() == ref]
                data = [a for a in ax.lines if a.get_gid() and a.get_gid() != ref]
                shaded = [c for c in ax.collections if (c.get_gid() or "").endswith(("/band", "/interval"))]
                self.assertTrue(refs and data, stem)
                self.assertLess(max(r.get_zorder() for r in refs),
                                min(a.get_zorder() for a in data + shaded), stem)

    def test_one_colour_per_method_everywhere(self):
        self.assertTrue(set(figures.COLOURS[m] for m in ("pg", "pg_ella", "tadell", "go_mtl", "tademtl", "sinapov",
                                                         "alpha")) <= set(figures.OKABE_ITO.values()))
        self.assertEqual(len(set(figures.COLOURS.values())), len(figures.COLOURS))
        figs = list(self.paper.values()) + [f for by_stem in self.per_run.values() for f in by_stem.values()]
        seen = 0
        for fig in figs:
            for ax in fig.axes:
                for a in ax.lines:
                    m = a.get_gid()
                    if m in figures.COLOURS:
                        self.assertEqual(to_hex(a.get_color()), figures.COLOURS[m].lower(), m)
                        seen += 1
        self.assertGreater(seen, 100)

    def test_policies_chosen_parameters_and_alpha(self):
        run = self.runs["cartpole"]
        data = figures.run_data(run, params=(2, "theta_F_thdot"))
        self.assertEqual(data.policies.cols, ("theta_F_th", "theta_F_thdot"))
        fig = dict(figures.run_figures(data))["policies"]
        ax = fig.axes[0]
        scatters = by_gid(ax.collections)
        rows = [r for r in run.rows("policies") if r["method"] == "tadell" and r["split"] == "test"]
        want = [(float(r["theta_F_th"]), float(r["theta_F_thdot"])) for r in rows]
        self.assertEqual([tuple(p) for p in scatters["tadell/test"].get_offsets()], want)
        self.assertTrue(all(0 < c.get_alpha() < 1 for c in scatters.values()))
        self.assertIn("theta_F_th", ax.get_xlabel())
        self.assertEqual(sum(len(c.get_offsets()) for c in scatters.values()), len(run.rows("policies")))
        # the default: the first two
        self.assertEqual(figures.run_data(run).policies.cols, ("theta_F_x", "theta_F_xdot"))

    def test_policies_parameters_a_run_lacks(self):
        data = figures.run_data(self.runs["sm"], params=(0, 3))
        self.assertIsNone(data.policies)
        self.assertIn("2 policy parameters", data.warnings[0])
        data = figures.run_data(self.runs["sm"], params=("theta_F_p", "theta_F_th"))
        self.assertIsNone(data.policies)
        self.assertIn("theta_F_th", data.warnings[0])


def cell(mean, n, se=None, ci=None):
    return {"mean": mean, "n": n, "se": se, "ci": ci, "values": [mean] * n}


def curve_entry(means, n, se=None):
    m = list(means)
    ses = [se] * len(m) if se is not None else [None] * len(m)
    lo = [x - 2 * se for x in m] if se is not None else [None] * len(m)
    hi = [x + 2 * se for x in m] if se is not None else [None] * len(m)
    first = cell(m[0], n, se, [lo[0], hi[0]] if se is not None else None)
    last = cell(m[-1], n, se, [lo[-1], hi[-1]] if se is not None else None)
    return {"iterations": len(m) - 1, "curve": {"mean": m, "se": ses, "ci_lo": lo, "ci_hi": hi},
            "first": first, "last": last, "auc": first}


def synthetic_summary(n, shift=0.0):
    """A summary.json of n trials (no interval when n = 1) with learning
    curves, zero-shot jumpstarts and a feature-subset study."""
    se = 0.05 if n > 1 else None
    ci = (lambda m: [m - 0.1, m + 0.1]) if n > 1 else (lambda m: None)
    zs = {m: {"reward": cell(-1.0 + j + shift, n, se, ci(-1.0 + j + shift)),
              "jumpstart": cell(0.5 * j + shift, n, se, ci(0.5 * j + shift))}
          for j, m in enumerate(["pg", "tadell", "sinapov"])}
    study = {v: {"tadell": {"reward": cell(-0.9 + k + shift, n, se), "jumpstart": cell(0.1 * k + shift, n, se)}}
             for k, v in enumerate(["m", "k", "m+k"])}
    return {"name": "synthetic", "domain": "sm", "trials": n,
            "phases": {"learning": {"pg": curve_entry([-2.0 + shift, -1.5 + shift, -1.0 + shift, -0.75 + shift], n, se),
                                    "tadell": curve_entry([-0.6 + shift, -0.55 + shift, -0.5 + shift, -0.5 + shift],
                                                          n, se),
                                    "lqr": curve_entry([-0.7 + shift], n, se)}},
            "zero_shot": zs, "studies": {"feature_subsets": study}}


def write_run(directory, summary):
    os.makedirs(directory, exist_ok=True)
    with open(os.path.join(directory, "summary.json"), "w") as f:
        json.dump(summary, f)
    with open(os.path.join(directory, "policies.csv"), "w") as f:
        f.write("trial,split,task,method,theta_F_p,theta_F_v\n0,train,0,alpha,-1,-2\n0,test,0,tadell,-1.5,-2.5\n")


@unittest.skipIf(figures is None, "needs numpy and matplotlib")
class SyntheticRunTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="tadell-figures-test-")
        self.addCleanup(shutil.rmtree, self.tmp)

    def test_no_band_nor_error_bar_with_one_trial(self):
        d = os.path.join(self.tmp, "one")
        write_run(d, synthetic_summary(1))
        figs = dict(figures.run_figures(figures.run_data(RunDir(d))))
        self.assertEqual(list(figs), ["learning", "zero_shot", "feature_subsets", "policies"])
        for stem in ("learning", "zero_shot", "feature_subsets"):
            ax = figs[stem].axes[0]
            drawn = [c for c in ax.collections if (c.get_gid() or "").endswith(("/band", "/interval"))]
            self.assertEqual(drawn, [], stem)
            self.assertIn("1 trial", texts(figs[stem]), stem)
            self.assertIn("no interval (fewer than 2 trials)", texts(figs[stem]), stem)
        lines = by_gid(figs["learning"].axes[0].lines)
        self.assertEqual(list(lines["tadell"].get_ydata()), [-0.6, -0.55, -0.5, -0.5])

    def test_spectral_radius_is_no_policy_parameter(self):
        # policies.csv ends with spectral_radius (since version 0.3.0): the policy
        # columns are the theta_ ones, so index 1 is still theta_F_v.
        d = os.path.join(self.tmp, "radius")
        write_run(d, synthetic_summary(2))
        with open(os.path.join(d, "policies.csv"), "w") as f:
            f.write("trial,split,task,method,theta_F_p,theta_F_v,spectral_radius\n"
                    "0,train,0,alpha,-1,-2,0.9\n0,test,0,tadell,-1.5,-2.5,1.1\n")
        data, why = figures.policies_data(RunDir(d), (1, 0))
        self.assertEqual(why, "")
        self.assertEqual(data.cols, ("theta_F_v", "theta_F_p"))
        self.assertEqual(data.n_params, 2)
        self.assertEqual(figures.policies_data(RunDir(d), (0, 2))[0], None)  # only 2 parameters
        self.assertEqual(figures.policies_data(RunDir(d), ("theta_F_p", "spectral_radius"))[0], None)

    def test_two_trials_draw_their_intervals(self):
        d = os.path.join(self.tmp, "two")
        write_run(d, synthetic_summary(2))
        figs = dict(figures.run_figures(figures.run_data(RunDir(d))))
        ax = figs["learning"].axes[0]
        v = band(ax, "tadell")
        self.assertEqual(sorted(set(np.round(v[v[:, 0] == 0][:, 1], 12))), [-0.7, -0.5])  # mean -0.6 ± 2 * 0.05
        (x, lo, hi), = intervals(figs["zero_shot"].axes[0], "tadell")
        self.assertEqual((lo, hi), (0.4, 0.6))
        self.assertIn("mean over 2 trials", texts(figs["learning"]))

    def test_several_runs_are_overlaid_and_labelled_by_directory(self):
        a, b = os.path.join(self.tmp, "a", "run"), os.path.join(self.tmp, "b", "run")
        write_run(a, synthetic_summary(2))
        write_run(b, synthetic_summary(3, shift=0.25))
        plot = load_plot()
        labels = plot.dir_labels([a, b])
        self.assertEqual(labels, ["a/run", "b/run"])
        group = figures.Group(tuple((figures.Source(lab, i), figures.run_data(RunDir(p)))
                                    for i, (lab, p) in enumerate(zip(labels, [a, b]))))
        figs = dict(figures.run_figures(group))
        ax = figs["learning"].axes[0]
        lines = by_gid(ax.lines)
        self.assertEqual(list(lines["a/run:tadell"].get_ydata()), [-0.6, -0.55, -0.5, -0.5])
        self.assertEqual(list(lines["b/run:tadell"].get_ydata()), [-0.6 + 0.25, -0.55 + 0.25, -0.5 + 0.25, -0.5 + 0.25])
        # a colour per method, a line style per directory
        self.assertEqual(lines["a/run:tadell"].get_color(), lines["b/run:tadell"].get_color())
        self.assertNotEqual(lines["a/run:tadell"].get_linestyle(), lines["b/run:tadell"].get_linestyle())
        self.assertEqual(lines["a/run:pg"].get_linestyle(), lines["a/run:tadell"].get_linestyle())
        legend = [t.get_text() for t in ax.get_legend().get_texts()]
        self.assertIn("a/run", legend)
        self.assertIn("b/run", legend)
        self.assertIn("2 trials (a/run), 3 trials (b/run)", texts(figs["learning"]))
        # points: a marker per directory
        zs = by_gid(figs["zero_shot"].axes[0].lines)
        self.assertNotEqual(zs["a/run:tadell"].get_marker(), zs["b/run:tadell"].get_marker())
        self.assertEqual(list(zs["b/run:tadell"].get_ydata()), [0.5 + 0.25])
        # policies: a panel per directory
        self.assertEqual(len(figs["policies"].axes), 2)

    def test_dir_labels(self):
        plot = load_plot()
        self.assertEqual(plot.dir_labels(["results/paper", "/x/new"]), ["paper", "new"])
        self.assertEqual(plot.dir_labels(["x/a/sm", "y/a/sm"]), ["x/a/sm", "y/a/sm"])
        self.assertEqual(plot.dir_labels(["p/sm", "p/sm/"]), ["sm (1)", "sm (2)"])

    def test_cli_formats_params_and_stale_figures(self):
        d = os.path.join(self.tmp, "run")
        write_run(d, synthetic_summary(2))
        out = os.path.join(self.tmp, "out")
        stems = ["learning", "zero_shot", "feature_subsets", "policies"]
        r = run_plot(d, "--out", out, "--format", "pdf,svg", "--params", "1,0")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stdout.split(), [os.path.join(out, "%s.%s" % (s, f)) for s in stems for f in ("pdf", "svg")])
        with open(os.path.join(out, "learning.pdf"), "rb") as f:
            self.assertEqual(f.read(5), b"%PDF-")
        with open(os.path.join(out, "learning.svg")) as f:
            self.assertIn("<svg", f.read())
        # png now: the pdf and svg of before are this script's stale figures
        r = run_plot(d, "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(sorted(os.listdir(out)), sorted([".plot-manifest"] + [s + ".png" for s in stems]))
        with open(os.path.join(out, ".plot-manifest")) as f:
            self.assertEqual(f.read().split(), sorted(s + ".png" for s in stems))
        for bad in (["--format", "jpg"], ["--params", "1"], ["--params", "0,0"], ["--params", "a,-1"]):
            r = run_plot(d, "--out", out, *bad)
            self.assertEqual(r.returncode, 2, bad)
            self.assertNotIn("Traceback", r.stderr, bad)

    def test_cli_several_directories(self):
        a, b = os.path.join(self.tmp, "a"), os.path.join(self.tmp, "b")
        write_run(a, synthetic_summary(2))
        write_run(b, synthetic_summary(2, shift=0.1))
        r = run_plot(a, b)
        self.assertEqual(r.returncode, 2)
        self.assertIn("--out", r.stderr)
        parent = os.path.join(self.tmp, "parent")
        write_run(os.path.join(parent, "sm"), synthetic_summary(2))
        r = run_plot(a, parent, "--out", os.path.join(self.tmp, "o"))
        self.assertEqual(r.returncode, 2)
        self.assertIn("not both", r.stderr)
        out = os.path.join(self.tmp, "o")
        r = run_plot(a, b, "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn(os.path.join(out, "learning.png"), r.stdout.split())
        # directories of runs: per run (matched by name) and the paper's figures, overlaid
        parent2 = os.path.join(self.tmp, "parent2")
        write_run(os.path.join(parent2, "sm"), synthetic_summary(2, shift=0.1))
        out2 = os.path.join(self.tmp, "o2")
        r = run_plot(parent, parent2, "--out", out2)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn(os.path.join(out2, "sm", "learning.png"), r.stdout.split())
        self.assertIn(os.path.join(out2, "fig1_learning.png"), r.stdout.split())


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
        self.assertEqual(list(figs["runtime"].axes[0].get_xticks()), [2, 4])
        self.assertEqual(list(figs["train_tasks"].axes[0].get_xticks()), [2, 4])

    def test_study_points_are_the_summary_means(self):
        # Figure 5's points: studies.feature_subsets.<subset>.<method>.jumpstart
        # means, which are the across-trial means of studies.csv's per-trial
        # task means (computed here independently, as a check).
        run = RunDir(SMOKE)
        ax = dict(figures.run_figures(figures.run_data(run)))["feature_subsets"].axes[0]
        st = run.summary.study("feature_subsets", "jumpstart")
        variants = figures.feature_order(sorted(st))
        acc = defaultdict(lambda: defaultdict(list))
        with open(os.path.join(SMOKE, "studies.csv"), newline="") as f:
            for r in csv.DictReader(f):
                if r["study"] == "feature_subsets":
                    acc[(r["variant"], r["method"])][int(r["trial"])].append(float(r["jumpstart"]))
        for method in ("tadell", "tademtl"):
            ys = list(by_gid(ax.lines)[method].get_ydata())
            self.assertEqual(ys, [st[v][method].mean for v in variants])
            want = [math.fsum(math.fsum(v) / len(v) for v in acc[(var, method)].values()) / len(acc[(var, method)])
                    for var in variants]
            np.testing.assert_allclose(ys, want, rtol=1e-12, atol=1e-15)

    def test_plot_cli(self):
        out = tempfile.mkdtemp(prefix="tadell-plot-test-")
        self.addCleanup(shutil.rmtree, out)
        p = run_plot(SMOKE, "--out", out)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(p.stdout.split(), [os.path.join(out, s + ".png") for s in RUN_FIGURES])
        for s in RUN_FIGURES:
            with open(os.path.join(out, s + ".png"), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")

    def test_the_same_run_twice_overlays_identical_lines(self):
        tmp = tempfile.mkdtemp(prefix="tadell-plot-test-")
        self.addCleanup(shutil.rmtree, tmp)
        os.symlink(os.path.abspath(SMOKE), os.path.join(tmp, "again"))
        run = figures.run_data(RunDir(SMOKE))
        again = figures.run_data(RunDir(os.path.join(tmp, "again")))
        group = figures.Group(((figures.Source("first", 0), run), (figures.Source("again", 1), again)))
        lines = by_gid(dict(figures.run_figures(group))["warm_start"].axes[0].lines)
        want = RunDir(SMOKE).summary.curve("warm_start", "tadell").mean
        self.assertEqual(list(lines["first:tadell"].get_ydata()), want)
        self.assertEqual(list(lines["again:tadell"].get_ydata()), want)


if __name__ == "__main__":
    unittest.main()
