#!/usr/bin/env python3
"""What calling gyrobench from Python costs, measured in one process.

1. gyrobench.run(case, "expm") against the same run from C++ (gyrobench._cpp_seconds(case,
   "expm", "run", n): run_case, what run() wraps — the solve, the reference, the error norms —
   without the document and its conversion to Python), each timed on the CPU clock in
   alternating rounds; the ratio is the median of the rounds' ratios.
2. verify_solver with a NumPy RK4: its whole CPU time against the time spent inside the Python
   solve itself (which holds the rhs calls it makes); the ratio is what gyrobench adds.

  bench_run.py [--rounds N]      prints one line per measurement
"""
import argparse
import os
import statistics
import sys
import time

import gyrobench
from numpy_rk4 import rk4_solve

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))


def cases():
    yield gyrobench.Case("r3-fixed-base")
    yield gyrobench.Case("r6-schuler")
    for f in ("zigzag-20-20.toml", "turning-circle.toml"):
        yield gyrobench.Case.from_file(os.path.join(SOURCE, "examples", "cases", f))


def python_seconds(case, solver, calls):
    t0 = time.process_time()
    for _ in range(calls):
        gyrobench.run(case, solver)
    return (time.process_time() - t0) / calls


def run_ratio(case, rounds):
    # Python's batches as long as the C++ side's (time_calls: at least 50 ms).
    once = gyrobench._cpp_seconds(case, "expm", "run", 1, min_batch_seconds=0.0)["us"] * 1e-6
    calls = max(1, int(0.05 / max(once, 1e-7)))
    ratios, py, cpp = [], [], []
    for _ in range(rounds):
        c = gyrobench._cpp_seconds(case, "expm", "run", 1, min_batch_seconds=0.05)["us"] * 1e-6
        p = python_seconds(case, "expm", calls)
        cpp.append(c)
        py.append(p)
        ratios.append(p / c)
    return statistics.median(py), statistics.median(cpp), statistics.median(ratios), min(ratios), max(ratios)


class TimedRk4:
    """The NumPy RK4, its own CPU time summed over its calls."""

    def __init__(self):
        self.seconds = 0.0
        self.solve = rk4_solve()

    def __call__(self, *args, **options):
        start = time.process_time()
        out = self.solve(*args, **options)
        self.seconds += time.process_time() - start
        return out


def verify_overhead(case, rounds):
    ratios = []
    for _ in range(rounds):
        solve = TimedRk4()
        t0 = time.process_time()
        gyrobench.verify_solver(case, solve, "bench_rk4", kind="fixed_step", order=4)
        ratios.append((time.process_time() - t0) / solve.seconds)
    return statistics.median(ratios), min(ratios), max(ratios)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rounds", type=int, default=7)
    a = ap.parse_args()
    for case in cases():
        py, cpp, r, lo, hi = run_ratio(case, a.rounds)
        print(f"run expm {case.id}: Python {py * 1e6:.1f} us, C++ {cpp * 1e6:.1f} us, ratio {r:.3f} (rounds {lo:.3f}-{hi:.3f})")
    for cid in ("r3-fixed-base", "r4-rolling"):
        r, lo, hi = verify_overhead(gyrobench.Case(cid), max(3, a.rounds // 2))
        print(f"verify_solver numpy rk4 {cid}: total / solve's own time {r:.3f} (rounds {lo:.3f}-{hi:.3f})")


if __name__ == "__main__":
    sys.exit(main())
