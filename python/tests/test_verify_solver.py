# A Python integrator under gyrobench's rules (verify_solver): an honest one passes with the
# numbers a built-in solver of the same method gets; wrong ones fail the rule they break.
import numpy as np
import pytest

import gyrobench
from conftest import rk4_solve


def _rows(rows):
    return {r["check"]: r for r in rows}


def test_numpy_rk4_has_order_4_as_odeints(cli_json, tmp_path):
    rows = _rows(gyrobench.verify_solver("r3-fixed-base", rk4_solve(), "np_rk4", kind="fixed_step", order=4))
    assert rows["order"]["verdict"] == "pass", rows["order"]["detail"]
    # The same method with the same steps as Boost.Odeint's rk4: the same ladder, the same
    # observed order to the digits printed (the two differ only in the order of additions).
    builtin = [r for r in gyrobench.verify("r3-fixed-base", "rk4")["checks"] if r["solver"] == "rk4"]
    assert rows["order"]["detail"].split(",")[0] == builtin[0]["detail"].split(",")[0]


def test_rk4_across_segments(source_dir):
    # The zig-zag's course changes are corners of the right-hand side: solved piece by piece the
    # method keeps its order (across them it would fall to 1).
    c = gyrobench.Case.from_file(source_dir / "examples/cases/zigzag-20-20.toml")
    rows = _rows(gyrobench.verify_solver(c, rk4_solve(), "np_rk4_zigzag", kind="fixed_step", order=4))
    assert rows["order"]["verdict"] == "pass", rows["order"]["detail"]


# Weights (1/4, 1/4, 1/4, 1/4): consistent (order 1 at least) but not the Runge-Kutta order
# conditions' (b.c = 1/2 holds, b.c^2 = 1/3 does not): order 2, declared 4 -> fails.
def test_wrong_rk4_fails_its_order():
    rows = _rows(gyrobench.verify_solver("r3-fixed-base", rk4_solve((0.25, 0.25, 0.25, 0.25)), "wrong_rk4",
                                         kind="fixed_step", order=4))
    assert rows["order"]["verdict"] == "fail", rows["order"]["detail"]


def test_method_class_sets_the_accuracy_bound():
    # The same solve judged in each class: a one-step pair's bound counts the time integrated (in
    # units of the fastest rate), a multistep method's the accepted steps, so 2,000 RK4 steps a
    # piece get the wider bound as 'multistep' (the default) and the narrower as 'one_step'.
    fixed = rk4_solve()

    def solve(rhs, t_span, x0, t_eval, rtol=None, atol=None, dt=None):
        return fixed(rhs, t_span, x0, t_eval, dt=(t_span[1] - t_span[0]) / 2000)

    multi = _rows(gyrobench.verify_solver("r3-fixed-base", solve, "cls_multi", kind="adaptive"))["accuracy"]
    one = _rows(gyrobench.verify_solver("r3-fixed-base", solve, "cls_one", kind="adaptive",
                                        method_class="one_step"))["accuracy"]
    assert "steps)" in multi["detail"], multi["detail"]
    assert "one-step method" in one["detail"], one["detail"]
    assert one["bound"] < multi["bound"], (one["detail"], multi["detail"])


def test_adaptive_that_ignores_its_tolerance_fails():
    # A fixed step dressed as adaptive: the error does not follow rtol.
    fixed = rk4_solve()

    def solve(rhs, t_span, x0, t_eval, rtol=None, atol=None, dt=None):
        return fixed(rhs, t_span, x0, t_eval, dt=20.0)

    rows = gyrobench.verify_solver("r3-fixed-base", solve, "deaf_rk4", kind="adaptive")
    verdicts = {r["check"]: r["verdict"] for r in rows}
    assert "fail" in verdicts.values(), rows


def test_a_raising_solver_fails_with_its_message():
    def solve(rhs, t_span, x0, t_eval, **options):
        raise ZeroDivisionError("boom")

    rows = gyrobench.verify_solver("r3-fixed-base", solve, "raises", kind="adaptive")
    assert all(r["verdict"] == "fail" for r in rows)
    assert any("ZeroDivisionError" in r["detail"] and "boom" in r["detail"] for r in rows)


def test_transposed_states_are_refused():
    # SciPy's sol.y is N x len(t_eval): returned as is, gyrobench says which shape it wanted.
    fixed = rk4_solve()

    def solve(rhs, t_span, x0, t_eval, rtol=None, atol=None, dt=None):
        states, counters = fixed(rhs, t_span, x0, t_eval, dt=dt)
        return states.T, counters

    rows = gyrobench.verify_solver("r3-fixed-base", solve, "transposed", kind="fixed_step", order=4)
    assert all(r["verdict"] == "fail" for r in rows)
    assert any("transpose" in r["detail"] for r in rows)


def test_rhs_evaluations_are_counted_by_gyrobench():
    calls = {"n": 0}
    fixed = rk4_solve()

    def solve(rhs, t_span, x0, t_eval, rtol=None, atol=None, dt=None):
        def counted(t, x):
            calls["n"] += 1
            return rhs(t, x)

        return fixed(counted, t_span, x0, t_eval, dt=dt)

    gyrobench.verify_solver("r3-fixed-base", solve, "counted", kind="fixed_step", order=4)
    assert calls["n"] > 0


def test_python_solvers_stay_out_of_the_listings():
    gyrobench.verify_solver("r3-fixed-base", rk4_solve(), "np_rk4_listed", kind="fixed_step", order=4)
    assert "np_rk4_listed" not in [s["id"] for s in gyrobench.list_solvers()]
    with pytest.raises(ValueError, match="unknown solver 'np_rk4_listed'"):
        gyrobench.run("r3-fixed-base", "np_rk4_listed")


def test_counters_without_steps_say_what_to_return():
    # A usage slip, not a numerical failure: ValueError naming the counter to return (was a row
    # "order FAIL: counters no solve can report").
    fixed = rk4_solve()

    def solve(rhs, t_span, x0, t_eval, **options):
        states, counters = fixed(rhs, t_span, x0, t_eval, dt=options["dt"])
        return states, {"rhs_evals": 4 * counters["steps_accepted"]}

    with pytest.raises(ValueError, match="solve's counters need 'steps_accepted', the steps it took"):
        gyrobench.verify_solver("r3-fixed-base", solve, "no_steps", kind="fixed_step", order=4)


def test_steps_claimed_but_not_taken_fail():
    # 2,000 Euler steps a piece that claim 2^40 accepted steps: the accuracy bound grows with the
    # steps, so a claim it cannot back must fail (it passed accuracy at an error of 7e-3).
    def euler(rhs, t_span, x0, t_eval, **options):
        grid = np.linspace(t_span[0], t_span[1], 2001)
        x, out, k = np.array(x0, dtype=float), [], 0
        for t in t_eval:
            while k < 2000 and grid[k + 1] <= t:
                x = x + (grid[k + 1] - grid[k]) * rhs(grid[k], x)
                k += 1
            out.append(x + (t - grid[k]) * rhs(grid[k], x))
        return np.array(out), {"steps_accepted": 2 ** 40}

    rows = gyrobench.verify_solver("r3-fixed-base", euler, "claims_steps", kind="adaptive")
    acc = [r for r in rows if r["check"] == "accuracy"]
    assert acc and acc[0]["verdict"] == "fail" and "counters no solve can report" in acc[0]["detail"], acc
