"""The build of `pip install .`: the project's CMake builds the extension _tadell.

The version is CMake's project version (CMakeLists.txt), which the CLI reports
too. CMake configures a Release build without tests and benchmarks in
build-pip/ (under the source tree; TADELL_PIP_BUILD_DIR changes it) for the
interpreter running pip, builds the target _tadell only, and the .so is
copied into the wheel beside python/tadell/. CMAKE_BUILD_PARALLEL_LEVEL sets
the build's jobs (default 2); TADELL_CMAKE_ARGS adds arguments.
"""

import os
import re
import shlex
import shutil
import subprocess
import sys
import sysconfig

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

SOURCE = os.path.dirname(os.path.abspath(__file__))


def cmake_version():
    with open(os.path.join(SOURCE, "CMakeLists.txt"), encoding="utf-8") as f:
        m = re.search(r"project\(\s*tadell\s+VERSION\s+([0-9.]+)", f.read())
    if not m:
        raise RuntimeError("CMakeLists.txt: no `project(tadell VERSION x.y.z ...)`")
    return m.group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        if shutil.which("cmake") is None:
            raise RuntimeError("tadell needs cmake (>= 3.22) to build; Debian: apt-get install "
                               "cmake (scripts/install-deps.sh installs every dependency)")
        build = os.environ.get("TADELL_PIP_BUILD_DIR", os.path.join(SOURCE, "build-pip"))
        args = ["-S", SOURCE, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                "-DCMAKE_UNITY_BUILD=ON", "-DTADELL_BUILD_TESTS=OFF", "-DTADELL_BUILD_BENCH=OFF",
                "-DTADELL_BUILD_PYTHON=ON", f"-DPython_EXECUTABLE={sys.executable}"]
        if shutil.which("ninja") and not os.path.exists(os.path.join(build, "CMakeCache.txt")):
            args += ["-G", "Ninja"]
        args += shlex.split(os.environ.get("TADELL_CMAKE_ARGS", ""))
        subprocess.run(["cmake", *args], check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", "2")
        subprocess.run(["cmake", "--build", build, "--target", "_tadell", "-j", jobs], check=True)
        suffix = sysconfig.get_config_var("EXT_SUFFIX")
        built = os.path.join(build, "python", "tadell", "_tadell" + suffix)
        if not os.path.exists(built):
            raise RuntimeError(f"CMake built no {built}: is pybind11 found for {sys.executable}? "
                               "(Debian: apt-get install pybind11-dev python3-dev)")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built, target)


setup(version=cmake_version(),
      ext_modules=[Extension("tadell._tadell", sources=[])],
      cmdclass={"build_ext": CMakeBuild},
      zip_safe=False)
