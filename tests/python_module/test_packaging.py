"""The package's metadata and its compiled part's description agree with what they describe.

- tadell.__version__ is the CLI's version (`tadell --version`) and CMake's
  project version, which setup.py reads for the package metadata;
- pyproject.toml declares numpy, pandas and scikit-learn;
- the type stubs (tadell/_tadell.pyi) name exactly the compiled module's
  public functions and classes, and each class's methods, with the
  parameter names of the module's own signatures;
- loaded into an interpreter it was not built for (simulated by a module
  file of another ABI tag), the package says which one it was built for.
"""

import ast
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

import tadell
from tadell import _tadell

BINARY = os.environ.get("TADELL_BINARY", "tadell")
SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
STUB = os.path.join(SOURCE, "python", "tadell", "_tadell.pyi")


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def stub_names():
    """{name: [parameter names]} of the stub's functions and methods ("Class.method")."""
    tree = ast.parse(read(STUB))
    out = {}

    def params(f):
        a = f.args
        return [x.arg for x in a.posonlyargs + a.args + a.kwonlyargs if x.arg != "self"]

    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            out[node.name] = params(node)
        elif isinstance(node, ast.ClassDef):
            out[node.name] = None
            for f in node.body:
                if isinstance(f, ast.FunctionDef):
                    out[f"{node.name}.{f.name}"] = params(f)
    return out


def module_params(obj):
    """The parameter names of a pybind11 function, from its signature line."""
    m = re.match(r"\w+\((.*?)\) ->", (obj.__doc__ or "").splitlines()[0] if obj.__doc__ else "")
    if not m:
        return None
    names = [p.split(":")[0].strip().lstrip("*") for p in m.group(1).split(",") if p.strip()]
    return [n for n in names if n not in ("self", "kwargs", "options")]


class Packaging(unittest.TestCase):
    def test_version(self):
        out = subprocess.run([BINARY, "--version"], capture_output=True, text=True, check=True)
        self.assertIn(tadell.__version__, out.stdout.split())
        cmake = read(os.path.join(SOURCE, "CMakeLists.txt"))
        self.assertEqual(re.search(r"project\(tadell VERSION ([0-9.]+)", cmake).group(1),
                         tadell.__version__)

    def test_declared_dependencies(self):
        text = read(os.path.join(SOURCE, "pyproject.toml"))
        deps = re.search(r"dependencies = \[(.*?)\]", text).group(1)
        for name in ("numpy", "pandas", "scikit-learn"):
            self.assertIn(f'"{name}', deps)

    def test_stubs_describe_the_module(self):
        stub = stub_names()
        public = {n for n in dir(_tadell) if not n.startswith("__") and n != "_supervised"}
        self.assertEqual({n for n in stub if "." not in n}, public)
        for name in public:
            obj = getattr(_tadell, name)
            if isinstance(obj, type):
                methods = {m for m in vars(obj) if not m.startswith("_")}
                self.assertEqual({k.split(".")[1] for k in stub if k.startswith(name + ".")
                                  and not k.endswith(".__init__")}, methods, name)
                for m in methods:
                    got = module_params(getattr(obj, m))
                    if got is not None and stub.get(f"{name}.{m}") is not None:
                        self.assertEqual(stub[f"{name}.{m}"], got, f"{name}.{m}")
            else:
                got = module_params(obj)
                if got is not None:
                    self.assertEqual([p for p in stub[name] if p not in ("tolerance",
                                     "max_iterations")], got, name)

    def test_another_interpreter_gets_a_clear_message(self):
        package = os.path.dirname(tadell.__file__)
        with tempfile.TemporaryDirectory() as tmp:
            copy = os.path.join(tmp, "tadell")
            shutil.copytree(package, copy, ignore=shutil.ignore_patterns("_tadell*.so",
                                                                         "__pycache__"))
            open(os.path.join(copy, "_tadell.cpython-27-x86_64-linux-gnu.so"), "w").close()
            proc = subprocess.run([sys.executable, "-c", "import tadell"], cwd=tmp,
                                  capture_output=True, text=True, env={"PYTHONPATH": tmp})
        self.assertNotEqual(proc.returncode, 0)
        self.assertIn("_tadell.cpython-27-x86_64-linux-gnu.so", proc.stderr)
        self.assertIn(f"Python {sys.version_info.major}.{sys.version_info.minor}", proc.stderr)


if __name__ == "__main__":
    unittest.main()
