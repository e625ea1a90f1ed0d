"""scripts/check_doc_numbers.py fails, naming the doc and both numbers, when
a quoted number differs from its file, and when a quoted sentence no longer
matches its entry (that it passes on the committed docs is ctest
doc_numbers)."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(REPO, "scripts", "check_doc_numbers.py")


class DocNumbersTest(unittest.TestCase):
    def setUp(self):
        # A copy of the docs beside the committed results (a symlink).
        self.root = tempfile.mkdtemp(prefix="tadell-doc-numbers-")
        self.addCleanup(shutil.rmtree, self.root)
        os.mkdir(os.path.join(self.root, "docs"))
        os.symlink(os.path.join(REPO, "results"), os.path.join(self.root, "results"))
        for doc in ("README.md", "docs/reproduction.md", "docs/results.md"):
            shutil.copy(os.path.join(REPO, doc), os.path.join(self.root, doc))

    def run_check(self, doc):
        return subprocess.run([sys.executable, SCRIPT, "--root", self.root, "--doc", doc],
                              capture_output=True, text=True)

    def edit(self, doc, old, new):
        path = os.path.join(self.root, doc)
        with open(path) as f:
            text = f.read()
        self.assertIn(old, text)
        with open(path, "w") as f:
            f.write(text.replace(old, new, 1))

    def assert_fails(self, doc, messages):
        p = self.run_check(doc)
        self.assertEqual(p.returncode, 1, p.stdout)
        for m in messages:
            self.assertIn(m, p.stdout)

    def test_a_stale_table_number_fails(self):
        self.edit("docs/results.md", "| `sm` | -1.626 ± 0.051 |", "| `sm` | -1.648 ± 0.051 |")
        self.assert_fails("docs/results.md", ["doc:   | `sm` | -1.648 ± 0.051", "files: | `sm` | -1.626 ± 0.051",
                                              ", 1 mismatches"])

    def test_a_stale_quote_and_an_edited_sentence_fail(self):
        # (The committed docs passing is ctest doc_numbers.)
        self.edit("docs/reproduction.md", "stabilises 5 of its 20", "stabilises 3 of its 20")
        self.edit("docs/reproduction.md", "beats PG trained for\n  100 iterations", "beats PG trained\n  100 times")
        self.assert_fails("docs/reproduction.md", ["doc:   3, 20, 2, 17", "files: 5, 20, 2, 17",
                                                   "0 matches (expected 1) of 'beats PG trained for 100 iterations",
                                                   ", 2 mismatches"])


if __name__ == "__main__":
    unittest.main()
