# Python's numbers are numbers: NumPy's scalars and 0-d arrays are taken wherever a float or an
# int is, with the same result; what is not a number is a TypeError naming the argument and what
# it takes, a number out of range a ValueError naming it and quoting the value.
import numpy as np
import pytest

import gyrobench
from conftest import rk4_solve


# Each NumPy spelling of a parameter's value gives the case of the plain float (its run bit for
# bit).  np.float32(0.03125) is exact in binary, so the float32 path is compared exactly too.
@pytest.mark.parametrize("value", [np.float64(0.03125), np.float32(0.03125), np.array(0.03125), np.int64(0) + 0.03125])
def test_numpy_parameters_are_the_floats(value):
    plain = gyrobench.run(gyrobench.Case("r3-fixed-base", s=0.03125), "expm")["states"]
    assert np.array_equal(gyrobench.run(gyrobench.Case("r3-fixed-base", s=value), "expm")["states"], plain)


def test_numpy_integer_seed():
    # The campaign's reproducer: "expected a number, got int64".
    a = gyrobench.Case("r6-schuler", seed=np.int64(3))
    b = gyrobench.Case("r6-schuler", seed=3)
    assert a.parameters == b.parameters


def test_numpy_options_and_orders():
    plain = gyrobench.run("r3-fixed-base", "dopri5", rtol=1e-8)["errors"]
    assert gyrobench.run("r3-fixed-base", "dopri5", rtol=np.float64(1e-8))["errors"] == plain
    assert gyrobench.run("r3-fixed-base", "dopri5", rtol=np.array(1e-8))["errors"] == plain
    rows = gyrobench.verify_solver("r3-fixed-base", rk4_solve(), "np_order", kind="fixed_step", order=np.int32(4))
    assert {r["check"]: r["verdict"] for r in rows}["order"] == "pass"


def test_counters_made_by_numpy_arithmetic():
    # A step count summed by NumPy is an int64: an honest RK4 stays honest.
    fixed = rk4_solve()

    def solve(rhs, t_span, x0, t_eval, **options):
        states, counters = fixed(rhs, t_span, x0, t_eval, dt=options["dt"])
        return states, {"steps_accepted": np.int64(counters["steps_accepted"]) * np.int64(1)}

    rows = gyrobench.verify_solver("r3-fixed-base", solve, "np_counters", kind="fixed_step", order=4)
    assert all(r["verdict"] == "pass" for r in rows), [r["detail"] for r in rows]


def test_a_float_counter_is_a_failed_solve_that_says_so():
    fixed = rk4_solve()

    def solve(rhs, t_span, x0, t_eval, **options):
        states, counters = fixed(rhs, t_span, x0, t_eval, dt=options["dt"])
        return states, {"steps_accepted": 3.5}

    rows = gyrobench.verify_solver("r3-fixed-base", solve, "float_counters", kind="fixed_step", order=4)
    assert any("counter steps_accepted: expected a whole number (int), got float" in r["detail"] for r in rows)


@pytest.mark.parametrize(
    "call, message",
    [
        # Not numbers: each names its argument and the type it got.
        (lambda: gyrobench.Case("r3-fixed-base", s="fast"), "parameter s: expected a real number, got str"),
        (lambda: gyrobench.Case("r3-fixed-base", s=True), "parameter s: expected a real number, got bool"),
        (lambda: gyrobench.Case("r3-fixed-base", s=np.array([0.1, 0.2])),
         "parameter s: expected a real number, got ndarray of shape \\(2,\\)"),
        (lambda: gyrobench.Case("r3-fixed-base", s=1j), "parameter s: expected a real number, got complex"),
        (lambda: gyrobench.Case(3), "id: expected a str, got int"),
        (lambda: gyrobench.run(["r3-fixed-base"], "rk4"), "case: expected a gyrobench.Case or a case id \\(str\\), got list"),
        (lambda: gyrobench.verify(3.0), "case: expected a gyrobench.Case or a case id \\(str\\), got float"),
        (lambda: gyrobench.run("r3-fixed-base", 4), "solver: expected a str, got int"),
        (lambda: gyrobench.verify("r3-fixed-base", ["rk4"]), "solver: expected a str, got list"),
        (lambda: gyrobench.run("r3-fixed-base", "dopri5", rtol="1e-6"), "rtol: expected a real number, got str"),
        (lambda: gyrobench.run("r3-fixed-base", "rk4", dt=[0.1]), "dt: expected a real number, got list"),
        (lambda: gyrobench.Case("r3-fixed-base").rhs("0", [0.0] * 4), "rhs: t: expected a real number, got str"),
        (lambda: gyrobench.verify_solver("r3-fixed-base", rk4_solve(), "x5", kind="fixed_step", order=4.0),
         "verify_solver: order: expected a whole number \\(int\\), got float"),
        (lambda: gyrobench.verify_solver("r3-fixed-base", rk4_solve(), 7, kind="fixed_step", order=4),
         "verify_solver: name: expected a str, got int"),
        (lambda: gyrobench.verify_solver("r3-fixed-base", 42, "x4", kind="fixed_step", order=4),
         "verify_solver: solve: expected a callable, got int"),
        (lambda: gyrobench.Case("r3-fixed-base").not_applicable_reason(None), "solver: expected a str, got NoneType"),
    ],
)
def test_what_is_not_a_number_is_a_type_error(call, message):
    with pytest.raises(TypeError, match=message):
        call()


@pytest.mark.parametrize(
    "call, message",
    [
        # Numbers out of range: named, the value quoted, never pybind11's "Unable to cast".
        (lambda: gyrobench.Case("r3-fixed-base", s=2 ** 2000), "parameter s: [0-9]{57}\.\.\. is outside double's range"),
        (lambda: gyrobench.verify_solver("r3-fixed-base", rk4_solve(), "x6", kind="fixed_step", order=2 ** 70),
         "verify_solver: order: expected a whole number from 0 to 100, got 1180591620717411303424"),
        (lambda: gyrobench.verify_solver("r3-fixed-base", rk4_solve(), "x7", kind="fixed_step", order=-1),
         "verify_solver: order: expected a whole number from 0 to 100, got -1"),
        (lambda: gyrobench._cpp_seconds("r3-fixed-base", "rk4", "solve", 2 ** 64),
         "repetitions: expected a whole number from 1 to 1000"),
    ],
)
def test_numbers_out_of_range_are_value_errors(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_no_message_is_pybind11s():
    # Every refusal above and in test_errors.py is gyrobench's own; pybind11's generic cast
    # message would name no argument.
    for call in (lambda: gyrobench.run(object(), "rk4"), lambda: gyrobench.Case("r3-fixed-base", s=object())):
        with pytest.raises(TypeError) as e:
            call()
        assert "Unable to cast" not in str(e.value) and "incompatible function arguments" not in str(e.value)
