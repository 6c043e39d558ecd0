# The suites run under ctest (label python), which sets PYTHONPATH to the build's module and
# GYRO_BIN and GYRO_SOURCE_DIR; run by hand, set the same.  A missing variable is an error, not a
# skip: a suite that cannot compare with the command line has not passed.
import json
import os
import pathlib
import subprocess
import sys

import pytest


def _env(name):
    value = os.environ.get(name)
    if not value:
        raise RuntimeError(f"{name} is not set (ctest sets it; see python/CMakeLists.txt)")
    return value


# The NumPy RK4 the suites score (rk4_solve), shared with benchmarks/python/bench_run.py.
sys.path.insert(0, str(pathlib.Path(_env("GYRO_SOURCE_DIR")) / "benchmarks" / "python"))
from numpy_rk4 import rk4_solve  # noqa: E402,F401


@pytest.fixture(scope="session")
def gyro_bin():
    return _env("GYRO_BIN")


@pytest.fixture(scope="session")
def source_dir():
    return pathlib.Path(_env("GYRO_SOURCE_DIR"))


@pytest.fixture(scope="session")
def cli(gyro_bin):
    """cli(*args) -> (exit code, stdout, stderr) of the gyrobench program (no shell)."""

    def run(*args):
        p = subprocess.run([gyro_bin, *args], capture_output=True, text=True, check=False)
        return p.returncode, p.stdout, p.stderr

    return run


@pytest.fixture(scope="session")
def cli_json(cli):
    def run(*args):
        code, out, err = cli(*args)
        assert code == 0, err
        return json.loads(out)

    return run
