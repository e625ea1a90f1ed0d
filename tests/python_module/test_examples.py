"""Every example under examples/ runs to the end, and says what it claims."""

import glob
import os
import re
import subprocess
import sys
import unittest

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXAMPLES = sorted(glob.glob(os.path.join(SOURCE, "examples", "*.py")))


def run(example, *args):
    proc = subprocess.run([sys.executable, example, *args], capture_output=True, text=True,
                          timeout=300)
    if proc.returncode != 0:
        raise AssertionError(f"{example} exited {proc.returncode}:\n{proc.stdout}{proc.stderr}")
    return proc.stdout


class Examples(unittest.TestCase):
    def test_every_example_is_checked(self):
        self.assertEqual([os.path.basename(e) for e in EXAMPLES], ["pendulum_lifelong.py", "school_tadell.py"],
                         "a new example needs its test here")

    def test_pendulum_lifelong(self):
        out = run(os.path.join(SOURCE, "examples", "pendulum_lifelong.py"), "--test", "8")
        rows = [line for line in out.splitlines() if re.match(r"^\s+\d+\.\d+\s+\d+\.\d+\s", line)]
        self.assertEqual(len(rows), 8, out)
        # TaDeLL's zero-shot policies start new pendulums better than theta_init.
        m = re.search(r"mean jumpstart .*: ([-+]\d+\.\d+) \(positive in (\d+) of 8\)", out)
        self.assertIsNotNone(m, out)
        self.assertGreater(float(m.group(1)), 0.0, out)
        self.assertGreaterEqual(int(m.group(2)), 5, out)
        # The same seed gives the same output (the module adds no randomness of its own).
        self.assertEqual(out, run(os.path.join(SOURCE, "examples", "pendulum_lifelong.py"),
                                  "--test", "8"))

    def test_school_tadell(self):
        example = os.path.join(SOURCE, "examples", "school_tadell.py")
        out = run(example)
        m = re.search(r"TaDeLL on 80 training schools .*: mean r2 ([-\d.]+) "
                      r"\(each school alone: ([-\d.]+)\)", out)
        self.assertIsNotNone(m, out)
        for r2 in m.groups():
            self.assertTrue(-1.0 < float(r2) < 1.0, out)
        # What its docstring says: the pooled model is the better zero-shot model (as the
        # CLI's runs of configs/school.yaml).
        self.assertIn("zero-shot on 59 held-out schools", out)
        mse = re.search(r"MSE over all held-out students: TaDeLL ([\d.]+), pooled ([\d.]+)", out)
        self.assertIsNotNone(mse, out)
        self.assertLess(float(mse.group(2)), float(mse.group(1)), out)
        self.assertEqual(out, run(example), "the same seed gives the same output")


if __name__ == "__main__":
    unittest.main()
