#!/usr/bin/env python3
"""SciPy's solve_ivp under gyrobench's rules, and its work beside gyrobench's solvers.

Every solve_ivp method (RK23, RK45, DOP853, Radau, BDF, LSODA) is judged by
gyrobench.verify_solver on every case a solver is judged on (the built-in cases that are not
asymptotic): the same rows, rules and verdicts as a built-in solver.  Then, on the same cases and
in the same process, each method and each of gyrobench's adaptive solvers (and the exact
propagator where it applies) runs over one rtol ladder; every rung's relative l-inf error against
the case's reference and its CPU time per solve are stored, from which the report takes, for each
accuracy target, the cheapest rung reaching it (the two measured in one run: their ratio is
what moving from SciPy to gyrobench's C++ buys).

The solve given to gyrobench: solve_ivp(rhs, t_span, x0, method, rtol, atol, dense_output=True)
on each smooth piece of the case's time line, the states read from its dense output at t_eval
(t_eval does not change SciPy's steps: it reads the same interpolant), the accepted steps from
sol.t and the Jacobians from sol.njev.  Radau, BDF and LSODA estimate their Jacobian by finite
differences (the solve contract passes no Jacobian); those evaluations are counted with the rest.
CPU time: time.process_time() around solve_ivp for SciPy, the thread's CPU clock around the C++
solve for gyrobench (gyrobench._cpp_seconds, the study's timing), each the median of --repetitions.

  score_scipy.py --out FILE [--cases ID,ID] [--methods RK45,...] [--repetitions N] [--quick]

writes FILE in the results schema (gyrobench.scores), for `gyrobench report --scores FILE`.
Exits 2 with a one-line message for bad arguments or a missing module.
"""
import argparse
import json
import os
import platform
import statistics
import sys
import tempfile
import time

METHODS = ["RK23", "RK45", "DOP853", "Radau", "BDF", "LSODA"]
# How each method's error builds up, which sets its accuracy bound (docs/verification-rules.md):
# the explicit pairs advance their higher-order solution (local extrapolation; SciPy's RK23, RK45
# and DOP853 docs) and Radau IIA its order-5 collocation solution against a lower-order
# estimate: 'one_step'.  BDF and LSODA are multistep methods.
METHOD_CLASS = {"RK23": "one_step", "RK45": "one_step", "DOP853": "one_step", "Radau": "one_step",
                "BDF": "multistep", "LSODA": "multistep"}
# The rtol ladder of the work rows (the achieved errors, not the rtols, are what is compared),
# walked from loose to tight and left once a rung reaches the tightest target: a tighter rung
# costs more and reaches no other target.
RTOLS = [10.0 ** -k for k in range(3, 13)]
QUICK_RTOLS = [1e-4, 1e-8]
TARGETS = [1e-6, 1e-10]  # the report's accuracy targets
# A rung's first timing above this many seconds is not repeated: its clock noise is small beside it.
LONG_RUNG_S = 0.5


def die(msg):
    print(f"score_scipy: {msg}", file=sys.stderr)
    sys.exit(2)


try:
    import numpy as np
    import scipy
    from scipy.integrate import solve_ivp

    import gyrobench
except ImportError as e:
    die(f"{e} (PYTHONPATH=build/python, and Debian's python3-numpy and python3-scipy)")


def solver_id(method):
    return "scipy_" + method.lower()


class ScipySolve:
    """verify_solver's solve() for one solve_ivp method; `seconds` sums the CPU time of its calls."""

    def __init__(self, method):
        self.method = method
        self.seconds = 0.0

    def __call__(self, rhs, t_span, x0, t_eval, rtol=None, atol=None, dt=None):
        start = time.process_time()
        sol = solve_ivp(rhs, t_span, x0, method=self.method, rtol=rtol, atol=atol, dense_output=True)
        self.seconds += time.process_time() - start
        if sol.status != 0:
            raise RuntimeError(sol.message)
        states = np.empty((len(t_eval), len(x0)))
        if len(t_eval) > 1:
            states[:-1] = sol.sol(t_eval[:-1]).T
        states[-1] = sol.y[:, -1]
        return states, {"steps_accepted": len(sol.t) - 1, "jacobian_evals": int(sol.njev)}


def bench_row(case, solver, rung, parameter, doc, timing):
    return {
        "case": case,
        "solver": solver,
        "rung": rung,
        "parameter": parameter,
        "rel_error": doc["errors"]["linf_rel"],
        "counters": doc["counters"],
        "cpu_time_us": timing["us"],
        "cv": timing["cv"],
        "repetitions": timing["repetitions"],
    }


def median_timing(seconds):
    mean = statistics.mean(seconds)
    return {"us": statistics.median(seconds) * 1e6, "cv": statistics.pstdev(seconds) / mean if mean > 0 else 0.0,
            "repetitions": len(seconds)}


def scipy_rungs(case, method, rtols, reps):
    rows = []
    for rtol in rtols:
        solve = ScipySolve(method)
        try:
            doc = gyrobench.run_solver(case, solve, solver_id(method), rtol=rtol, method_class=METHOD_CLASS[method])
        except (RuntimeError, ValueError) as e:
            print(f"  {solver_id(method)} on {case.id} at rtol {rtol:.0e}: {e}", file=sys.stderr)
            continue
        seconds = [solve.seconds]
        while len(seconds) < reps and seconds[0] < LONG_RUNG_S:
            solve.seconds = 0.0
            gyrobench.run_solver(case, solve, solver_id(method), rtol=rtol, method_class=METHOD_CLASS[method])
            seconds.append(solve.seconds)
        rows.append(bench_row(case.id, solver_id(method), f"rtol={rtol:.0e}", rtol, doc, median_timing(seconds)))
        if doc["errors"]["linf_rel"] <= min(TARGETS):
            break
    return rows


def gyrobench_rungs(case, solver, rtols, reps):
    """The solver's ladder (one rung for the exact propagator), each rung timed by the study's
    timing (gyrobench._cpp_seconds: batches of at least 20 ms, the median of `reps`)."""
    if case.not_applicable_reason(solver["id"]):
        return []
    exact = solver["kind"] == "exact"
    rows = []
    for rtol in [None] if exact else rtols:
        rung, parameter = ("exact", 0.0) if exact else (f"rtol={rtol:.0e}", rtol)
        try:
            doc = gyrobench.run(case, solver["id"], rtol=rtol)
        except (RuntimeError, ValueError) as e:
            print(f"  {solver['id']} on {case.id} at {rung}: {e}", file=sys.stderr)
            continue
        timing = gyrobench._cpp_seconds(case, solver["id"], "solve", reps, rtol=rtol)
        rows.append(bench_row(case.id, solver["id"], rung, parameter, doc, timing))
        if doc["errors"]["linf_rel"] <= min(TARGETS):
            break
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", required=True, help="the scores document to write (gyrobench.scores)")
    ap.add_argument("--cases", help="comma-separated case ids (default: every case a solver is judged on)")
    ap.add_argument("--methods", help="comma-separated solve_ivp methods (default: all six)")
    ap.add_argument("--repetitions", type=int, default=3,
                    help=f"timings per rung, the median kept (default 3; a SciPy rung over {LONG_RUNG_S} s is timed once)")
    ap.add_argument("--quick", action="store_true", help="two rtol rungs only (a check that it runs, not a measurement)")
    a = ap.parse_args()
    if a.repetitions < 1:
        die("--repetitions must be at least 1")
    judged = [c["id"] for c in gyrobench.list_cases() if c["kind"] != "asymptotic"]
    case_ids = a.cases.split(",") if a.cases else judged
    for c in case_ids:
        if c not in judged:
            die(f"--cases: '{c}' is not a case solvers are judged on ({', '.join(judged)})")
    methods = a.methods.split(",") if a.methods else METHODS
    for m in methods:
        if m not in METHODS:
            die(f"--methods: '{m}' is not a solve_ivp method ({', '.join(METHODS)})")
    out_dir = os.path.dirname(os.path.abspath(a.out))
    if not os.path.isdir(out_dir) or os.path.isdir(a.out):
        die(f"--out {a.out}: not a file in an existing folder")
    rtols = QUICK_RTOLS if a.quick else RTOLS

    ours = [s for s in gyrobench.list_solvers() if s["kind"] in ("adaptive", "exact")]
    doc = {
        "schema": "gyrobench.scores",
        "schema_version": 1,
        "environment": {
            "gyrobench version": gyrobench.__version__,
            "python": platform.python_version(),
            "numpy": np.__version__,
            "scipy": scipy.__version__,
            "host": platform.node(),
            "machine": platform.machine(),
            "rtol_ladder": ", ".join(f"{r:.0e}" for r in rtols),
            "repetitions": str(a.repetitions),
        },
        "solvers": [],
        "checks": [],
        "work": [],
    }
    for m in methods:
        doc["solvers"].append({
            "id": solver_id(m), "kind": "adaptive", "order": 0, "order_kind": "variable", "stiff": m in ("Radau", "BDF", "LSODA"),
            "family": f"SciPy {scipy.__version__}", "description": f"scipy.integrate.solve_ivp(method='{m}')",
            "origin": "third-party",
        })
    for s in ours:
        doc["solvers"].append({
            "id": s["id"], "kind": s["kind"], "order": s["order"], "order_kind": s["order_kind"], "stiff": s["stiff"],
            "family": s["family"], "description": s["description"], "origin": s["origin"],
        })
    for n, cid in enumerate(case_ids, 1):
        case = gyrobench.Case(cid)
        print(f"score_scipy: [{n}/{len(case_ids)}] {cid} ...", file=sys.stderr, flush=True)
        for m in methods:
            doc["checks"].extend(gyrobench.verify_solver(case, ScipySolve(m), solver_id(m), kind="adaptive",
                                                         method_class=METHOD_CLASS[m]))
            doc["work"].extend(scipy_rungs(case, m, rtols, a.repetitions))
        for s in ours:
            doc["work"].extend(gyrobench_rungs(case, s, rtols, a.repetitions))
    text = gyrobench.scores_json(json.dumps(doc))
    # Whole or not at all: a temporary file of our own beside FILE, renamed over it.
    fd, tmp = tempfile.mkstemp(prefix=".score_scipy.", dir=out_dir)
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
        os.replace(tmp, a.out)
    except BaseException:
        os.unlink(tmp)
        raise
    failed = sum(1 for r in doc["checks"] if r["verdict"] == "fail")
    print(f"score_scipy: {len(doc['checks'])} checks ({failed} failed), {len(doc['work'])} work rows -> {a.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
