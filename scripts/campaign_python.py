"""The Python module's side of hostile_campaign.py, run in the module's interpreter
(build/gyrobench-python).  Modes:

  threads-numbers ROUNDS  run, verify and verify_solver (a new name each time) from four threads,
                          every result against the single-threaded one; random NumPy spellings of
                          numbers against the plain ones, and wrong types against their message.
                          Prints "FINDING <threads|numbers> <text>" lines.
  sigint DIR              a 4-hour voyage's case built in DIR, "ready" printed, then verify():
                          prints "interrupted" at KeyboardInterrupt, "finished" if it ran to its end.
"""
import os
import random
import sys
import threading

import numpy as np

import gyrobench

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "benchmarks", "python"))
from four_hour_voyage import write_four_hour_case  # noqa: E402
from numpy_rk4 import rk4_solve  # noqa: E402

CASE = "r3-fixed-base"


def finding(kind, text):
    print(f"FINDING {kind} {text}", flush=True)


def threads(rounds):
    def rows(r):
        return [{k: v for k, v in row.items() if k != "solver"} for row in r]

    calls = [
        lambda k: gyrobench.run(CASE, "rk4")["errors"],
        lambda k: gyrobench.run(CASE, "dopri5", rtol=1e-8)["errors"],
        lambda k: gyrobench.verify(CASE, "dopri5")["checks"],
        lambda k: rows(gyrobench.verify_solver(CASE, rk4_solve(), f"campaign_{k}", kind="fixed_step", order=4)),
    ]
    want = [f("alone") for f in calls]

    def worker(w):
        rng = random.Random(w)
        for r in range(3 * rounds):
            i = rng.randrange(len(calls))
            try:
                if calls[i](f"{w}_{r}") != want[i]:
                    finding("threads", f"call {i} in thread {w}, round {r}: a result other than alone")
            except Exception as e:  # noqa: BLE001 - every exception is a finding
                finding("threads", f"call {i} in thread {w}: {type(e).__name__}: {e}")

    ts = [threading.Thread(target=worker, args=(w,)) for w in range(4)]
    for t in ts:
        t.start()
    for t in ts:
        t.join()


GOOD = [np.float64, np.float32, np.longdouble, lambda v: np.array(v), lambda v: np.array(v, dtype=np.float32)]
BAD = [(np.str_("0.1"), "str_"), (np.bool_(True), "bool"), (np.array([0.1, 0.2]), "ndarray"), (np.complex128(1j), "complex")]


def numbers(rounds):
    rng = random.Random(3)
    plain = gyrobench.run(gyrobench.Case(CASE, s=0.03125), "expm")["states"]
    plain_order = {r["check"]: r["detail"] for r in
                   gyrobench.verify_solver(CASE, rk4_solve(), "campaign_plain", kind="fixed_step", order=4)}
    for r in range(rounds):
        spell = rng.choice(GOOD)
        got = gyrobench.run(gyrobench.Case(CASE, s=spell(0.03125)), "expm")["states"]  # 2^-5: exact in every type
        if not np.array_equal(got, plain):
            finding("numbers", f"s = {spell.__name__ if hasattr(spell, '__name__') else 'array'}(0.03125) ran differently")
        itype = rng.choice([np.int8, np.int16, np.int32, np.int64, np.uint8, np.uint64])
        rows = gyrobench.verify_solver(CASE, rk4_solve(), f"campaign_n{r}", kind="fixed_step", order=itype(4))
        if {row["check"]: row["detail"] for row in rows} != plain_order:
            finding("numbers", f"order = {itype.__name__}(4) judged differently")
        value, name = rng.choice(BAD)
        for call in (lambda: gyrobench.Case(CASE, s=value), lambda: gyrobench.run(CASE, "dopri5", rtol=value)):
            try:
                call()
                finding("numbers", f"{name} taken as a number")
            except (TypeError, ValueError) as e:
                if "Unable to cast" in str(e) or "incompatible function arguments" in str(e) or name not in str(e):
                    finding("numbers", f"{name}: {e}")
            except Exception as e:  # noqa: BLE001
                finding("numbers", f"{name}: {type(e).__name__}: {e}")


def sigint(folder):
    case = gyrobench.Case.from_file(write_four_hour_case(folder))
    print("ready", flush=True)
    try:
        gyrobench.verify(case)
        print("finished", flush=True)
    except KeyboardInterrupt:
        print("interrupted", flush=True)


if __name__ == "__main__":
    if sys.argv[1] == "threads-numbers":
        threads(int(sys.argv[2]))
        numbers(int(sys.argv[2]))
    else:
        sigint(sys.argv[2])
