# The suites run under ctest (label python), which sets PYTHONPATH to the build's module and
# GYRO_BIN and GYRO_SOURCE_DIR; run by hand, set the same.  A missing variable is an error, not a
# skip: a suite that cannot compare with the command line has not passed.
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest


def _env(name):
    value = os.environ.get(name)
    if not value:
        raise RuntimeError(f"{name} is not set (ctest sets it; see python/CMakeLists.txt)")
    return value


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


def rk4_solve(weights=(1 / 6, 1 / 3, 1 / 3, 1 / 6)):
    """The classical explicit RK4 in NumPy, written to verify_solver's solve() contract: fixed
    step dt, shortened to land on each t_eval.  `weights` other than the classical ones make a
    wrong method."""
    b1, b2, b3, b4 = weights

    def solve(rhs, t_span, x0, t_eval, rtol=None, atol=None, dt=None):
        t, x = t_span[0], np.array(x0, dtype=float)
        out, steps = [], 0
        for target in t_eval:
            while t < target:
                h = min(dt, target - t)
                k1 = rhs(t, x)
                k2 = rhs(t + h / 2, x + h / 2 * k1)
                k3 = rhs(t + h / 2, x + h / 2 * k2)
                k4 = rhs(t + h, x + h * k3)
                x = x + h * (b1 * k1 + b2 * k2 + b3 * k3 + b4 * k4)
                t = target if h >= target - t else t + h
                steps += 1
            out.append(x.copy())
        return np.array(out), {"steps_accepted": steps}

    return solve
