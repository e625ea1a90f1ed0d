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
        self.assertEqual([os.path.basename(e) for e in EXAMPLES], ["pendulum_lifelong.py"],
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


if __name__ == "__main__":
    unittest.main()
