"""The scripts' command lines: a missing directory is one line on stderr and
exit 2 (no traceback), --help works, and plot.py removes only the stale
figures it wrote itself."""
import importlib.util
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPTS = os.path.join(REPO, "scripts")
SCRIPT_NAMES = ["check_summary.py", "check_models.py", "claims.py", "plot.py", "check_supervised.py",
                "task_scores.py"]


def run(script, *args):
    return subprocess.run([sys.executable, os.path.join(SCRIPTS, script)] + list(args),
                          capture_output=True, text=True, timeout=120)


class CommandLineTest(unittest.TestCase):
    def test_missing_directory_is_one_line_and_exit_2(self):
        missing = os.path.join(tempfile.gettempdir(), "tadell-no-such-dir-%d" % os.getpid())
        for script in SCRIPT_NAMES:
            r = run(script, missing)
            self.assertEqual(r.returncode, 2, script + ": " + r.stderr)
            self.assertNotIn("Traceback", r.stderr, script)
            lines = [line for line in r.stderr.splitlines() if line.strip()]
            self.assertEqual(len(lines), 1, script + ": " + r.stderr)
            self.assertIn(missing, lines[0], script)
            self.assertIn("no such directory", lines[0], script)

    def test_help_prints_usage_and_exits_0(self):
        for script in SCRIPT_NAMES:
            r = run(script, "--help")
            self.assertEqual(r.returncode, 0, script + ": " + r.stderr)
            self.assertTrue(r.stdout.startswith("usage: " + script), script + ": " + r.stdout)


def load_plot():
    spec = importlib.util.spec_from_file_location("tadell_plot_script", os.path.join(SCRIPTS, "plot.py"))
    module = importlib.util.module_from_spec(spec)
    sys.path.insert(0, SCRIPTS)
    try:
        spec.loader.exec_module(module)
    finally:
        sys.path.remove(SCRIPTS)
    return module


def have_matplotlib():
    try:
        import matplotlib  # noqa: F401
        import numpy  # noqa: F401
    except ImportError:
        return False
    return True


@unittest.skipUnless(have_matplotlib(), "plot.py needs numpy and matplotlib (run with /usr/bin/python3)")
class StalePlotsTest(unittest.TestCase):
    def setUp(self):
        self.out = tempfile.mkdtemp(prefix="tadell-plots-test-")
        self.plot = load_plot()

    def tearDown(self):
        shutil.rmtree(self.out)

    def touch(self, rel):
        path = os.path.join(self.out, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write("x")
        return path

    def test_removes_only_its_own_figures_that_were_not_rewritten(self):
        first = [self.touch("a.png"), self.touch("sm/b.png"), self.touch("sm/c.png")]
        self.plot.drop_stale(self.out, first)
        mine = self.touch("notes.txt")        # the user's file: never listed, never removed
        second = [first[0], first[2]]          # sm/b.png has no data this time
        self.plot.drop_stale(self.out, second)
        self.assertTrue(os.path.exists(first[0]))
        self.assertFalse(os.path.exists(first[1]))
        self.assertTrue(os.path.exists(first[2]))
        self.assertTrue(os.path.exists(mine))
        with open(os.path.join(self.out, self.plot.MANIFEST)) as f:
            self.assertEqual(f.read().split(), ["a.png", "sm/c.png"])

    def test_a_manifest_never_reaches_outside_the_directory(self):
        outside = tempfile.NamedTemporaryFile(delete=False)
        outside.close()
        try:
            with open(os.path.join(self.out, self.plot.MANIFEST), "w") as f:
                f.write(os.path.relpath(outside.name, self.out) + "\n" + outside.name + "\n")
            self.plot.drop_stale(self.out, [self.touch("a.png")])
            self.assertTrue(os.path.exists(outside.name))
        finally:
            os.remove(outside.name)


if __name__ == "__main__":
    unittest.main()
