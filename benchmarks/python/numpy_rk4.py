"""The classical explicit Runge-Kutta method of order 4 in NumPy, written to verify_solver's
solve() contract: a fixed step dt, shortened to land on each t_eval.  The tests score it (order
4 on r3-fixed-base, as Boost.Odeint's rk4) and, with other weights, a wrong method; bench_run.py
times gyrobench around it."""
import numpy as np

CLASSICAL = (1 / 6, 1 / 3, 1 / 3, 1 / 6)


def rk4_solve(weights=CLASSICAL):
    """solve(rhs, t_span, x0, t_eval, rtol=None, atol=None, dt=None) -> (states, counters).
    `weights` other than the classical ones make a wrong method: (1/4, 1/4, 1/4, 1/4) is
    consistent, meets b.c = 1/2 but not b.c^2 = 1/3, and so has order 2."""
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
