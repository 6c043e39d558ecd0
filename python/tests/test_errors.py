# Bad input raises ValueError with the command line's one-line message (its stderr without the
# "gyrobench: " prefix); a failed solve raises RuntimeError.
import os
import pathlib

import numpy as np
import pytest

import gyrobench
from conftest import rk4_solve


def _cli_message(cli, *args):
    code, _, err = cli(*args)
    assert code == 2, err
    assert err.startswith("gyrobench: ") and err.count("\n") == 1
    return err[len("gyrobench: "):].rstrip("\n")


def test_not_applicable_is_the_clis(cli):
    msg = _cli_message(cli, "run", "m2-kinematics", "--solver", "expm")
    with pytest.raises(ValueError) as e:
        gyrobench.run("m2-kinematics", "expm")
    assert str(e.value) == msg


def test_parameter_errors_are_the_clis(cli):
    msg = _cli_message(cli, "run", "r3-fixed-base", "--solver", "expm", "--set", "nosuch=1")
    with pytest.raises(ValueError) as e:
        gyrobench.Case("r3-fixed-base", nosuch=1)
    assert str(e.value) == msg
    msg = _cli_message(cli, "run", "r3-fixed-base", "--solver", "expm", "--set", "s=-1")
    with pytest.raises(ValueError) as e:
        gyrobench.Case("r3-fixed-base", s=-1)
    assert str(e.value) == msg


def test_case_file_errors_are_the_clis(cli, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[case]\nid = \"x\"\n[instrument]\nsss = 1\n")
    msg = _cli_message(cli, "run", "--case-file", str(bad), "--solver", "expm")
    with pytest.raises(ValueError) as e:
        gyrobench.Case.from_file(bad)
    assert str(e.value) == msg


def test_option_errors_are_the_clis(cli):
    msg = _cli_message(cli, "run", "r3-fixed-base", "--solver", "dopri5", "--rtol", "2")
    with pytest.raises(ValueError) as e:
        gyrobench.run("r3-fixed-base", "dopri5", rtol=2)
    assert str(e.value) == msg


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: gyrobench.Case("no-such-case"), "unknown case 'no-such-case'"),
        # A case file's values are its keys (was "has no parameter 's' (it accepts:)", an empty list).
        (lambda: gyrobench.Case.from_file(pathlib.Path(os.environ["GYRO_SOURCE_DIR"]) / "examples/cases/r3-fixed-base.toml",
                                          s=0.1), "has no parameters, so none named 's'"),
        # The option as Python spells it (was "give --atol").
        (lambda: gyrobench.run(gyrobench.Case("r3-fixed-base", alpha0=1e-299, beta0=0, gamma0=0, U=0), "dopri5"),
         "is below the smallest normal double \\(.*\\); give atol, or larger"),
        (lambda: gyrobench.run("r3-fixed-base", "no_such_solver"), "unknown solver 'no_such_solver'"),
        (lambda: gyrobench.Case("r3-fixed-base").rhs(0.0, [1.0, 2.0]), "rhs: x: expected 4 numbers, got 2"),
        (lambda: gyrobench.Case("r3-fixed-base").rhs(0.0, [1.0, 2.0, np.nan, 0.0]), "rhs: x: entry 2 is not finite"),
        (lambda: gyrobench.Case("r3-fixed-base").rhs(np.inf, [0.0] * 4), "rhs: t is not finite"),
        (lambda: gyrobench.Case("r3-fixed-base").reference([5.0, 1.0]), "non-decreasing"),
        (lambda: gyrobench.Case("r3-fixed-base").reference([1e9]), "within the case's interval"),
        (lambda: gyrobench.Case("m5-gyroframe-merkin").jacobian(0.0, [0.0] * 6), "gives no Jacobian"),
        (lambda: gyrobench.verify_solver("r9-short-period", rk4_solve(), "x1", kind="fixed_step", order=4), "asymptotic"),
        (lambda: gyrobench.verify_solver("r3-fixed-base", rk4_solve(), "rk4", kind="fixed_step", order=4),
         "built-in solver's name"),
        (lambda: gyrobench.verify_solver("r3-fixed-base", rk4_solve(), "Bad-Name", kind="fixed_step", order=4),
         "verify_solver: name 'Bad-Name' is not \\[a-z0-9_\\]\\+"),
        (lambda: gyrobench.verify_solver("r3-fixed-base", rk4_solve(), "x2", kind="stiff", order=4), "kind must be"),
        (lambda: gyrobench.verify_solver("r3-fixed-base", rk4_solve(), "x3", kind="fixed_step"), "order must be >= 1"),
        (lambda: gyrobench.verify_solver("r3-fixed-base", rk4_solve(), "x4", method_class="pair"),
         "method_class must be 'multistep' or 'one_step', got 'pair'"),
    ],
)
def test_bad_input_raises_value_error(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_a_name_is_a_label_not_a_registration():
    # Nothing is registered: the same name may be judged again with another kind or order, and
    # each call is judged by its own declaration (RK4 declared order 3 fails the order rule).
    rows4 = gyrobench.verify_solver("r3-fixed-base", rk4_solve(), "kept", kind="fixed_step", order=4)
    rows3 = gyrobench.verify_solver("r3-fixed-base", rk4_solve(), "kept", kind="fixed_step", order=3)
    assert {r["check"]: r["verdict"] for r in rows4}["order"] == "pass"
    assert {r["check"]: r["verdict"] for r in rows3}["order"] == "fail"
    assert "kept" not in [s["id"] for s in gyrobench.list_solvers()]


def test_a_failed_solve_raises_runtime_error(cli):
    # rk4 at a step beyond its stability limit on the nutation's fast rate diverges: the command
    # line exits 1 with the message the exception carries.
    code, _, err = cli("run", "r2-nutation", "--solver", "rk4", "--set", "n_out=2", "--dt", "2")
    assert code == 1
    with pytest.raises(RuntimeError) as e:
        gyrobench.run(gyrobench.Case("r2-nutation", n_out=2), "rk4", dt=2)
    assert "gyrobench: " + str(e.value) + "\n" == err
