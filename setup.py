# The compiled module gyrobench built by CMake (its target gyro_python), for setuptools: `pip
# install --no-build-isolation .` and `python3 -m build --no-isolation --wheel` call it.  The
# version is CMake's project version (CMakeLists.txt), the one `gyrobench --version` prints.
#
# GYRO_CMAKE_BUILD_DIR names an existing build folder to build the module in (the tests reuse the
# README's build/); without it a fresh one under setuptools' build_temp is configured for the
# interpreter running pip (Release, no tests, no benchmarks).  CMAKE_BUILD_PARALLEL_LEVEL sets
# the build's jobs (default: the machine's CPUs).
import os
import pathlib
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


def cmake_version():
    text = (ROOT / "CMakeLists.txt").read_text()
    m = re.search(r"^project\(gyrobench VERSION ([0-9.]+) ", text, re.M)
    if not m:
        raise RuntimeError("CMakeLists.txt has no project(gyrobench VERSION ...)")
    return m.group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = os.environ.get("GYRO_CMAKE_BUILD_DIR")
        if build:
            build = pathlib.Path(build).resolve()
        else:
            build = pathlib.Path(self.build_temp).resolve() / "cmake"
            build.mkdir(parents=True, exist_ok=True)
            subprocess.run(
                ["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                 "-DGYRO_WITH_PYTHON=ON", "-DGYRO_BUILD_TESTS=OFF", "-DGYRO_BUILD_BENCHMARKS=OFF",
                 f"-DPython3_EXECUTABLE={sys.executable}"],
                check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        subprocess.run(["cmake", "--build", str(build), "--target", "gyro_python", "-j", jobs], check=True)
        built = sorted((build / "python").glob("gyrobench*.so"))
        if len(built) != 1:
            raise RuntimeError(f"the CMake build left {len(built)} modules in {build / 'python'}, not one")
        out = pathlib.Path(self.get_ext_fullpath(ext.name))
        out.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], out)
        shutil.copyfile(ROOT / "python" / "gyrobench.pyi", out.parent / "gyrobench.pyi")


# No Python packages (the folders at the top are C++ layers); setuptools' own build files go
# under build/python-package, beside the README's CMake build, not over it.
setup(
    version=cmake_version(),
    packages=[],
    py_modules=[],
    ext_modules=[Extension("gyrobench", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": "build/python-package"}},
)
