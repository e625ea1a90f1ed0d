"""The examples of docs/python.md run, and say what the text says they do.

Every fenced ```python block of docs/python.md is executed in order in one
namespace (from the repository's root, so data/ paths resolve); a block's
own assert statements are its checks (the GridSearchCV's best parameters,
the pickle round trip's bit-for-bit predictions, the zero-shot scores).
"""

import os
import re
import unittest

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DOC = os.path.join(SOURCE, "docs", "python.md")


def blocks():
    with open(DOC, encoding="utf-8") as f:
        return re.findall(r"^```python\n(.*?)^```$", f.read(), flags=re.S | re.M)


class DocExamples(unittest.TestCase):
    def test_the_examples_run(self):
        code = blocks()
        self.assertGreaterEqual(len(code), 4, "docs/python.md lost its examples")
        namespace = {"__name__": "docs_python_md"}
        cwd = os.getcwd()
        os.chdir(SOURCE)
        try:
            for i, block in enumerate(code):
                with self.subTest(block=i, first_line=block.splitlines()[0]):
                    exec(compile(block, f"docs/python.md block {i}", "exec"), namespace)
        finally:
            os.chdir(cwd)


if __name__ == "__main__":
    unittest.main()
