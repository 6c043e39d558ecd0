# The module under threads: run, verify and verify_solver with a new name each time, from several
# Python threads at once.  Every call releases the GIL while it works, and a verify_solver's
# integrator is a value of that call alone, never registered; each result must equal the one the
# same call gives alone.  Run by ctest (python.threads), and by CI under ThreadSanitizer
# (python/tests/tsan_threads.sh), where a race in the module or the catalogue stops the run.
import threading

import gyrobench
from conftest import rk4_solve

CASE = "r3-fixed-base"
ROUNDS = 12  # per thread: 4 threads x 12 rounds = 48 calls, 12 of them verify_solver with a new name
THREADS = 4


def _own_rows(rows):
    # A Python solver's rows name it; the name is the only thing that differs between rounds.
    return [{k: v for k, v in r.items() if k != "solver"} for r in rows]


def _calls():
    return {
        "run_rk4": lambda k: gyrobench.run(CASE, "rk4")["errors"],
        "run_dopri5": lambda k: gyrobench.run(CASE, "dopri5", rtol=1e-8)["errors"],
        "verify_dopri5": lambda k: gyrobench.verify(CASE, "dopri5")["checks"],
        "verify_solver": lambda k: _own_rows(
            gyrobench.verify_solver(CASE, rk4_solve(), f"thread_rk4_{k}", kind="fixed_step", order=4)),
    }


def test_concurrent_calls_give_the_single_threaded_results():
    calls = _calls()
    want = {name: f("alone") for name, f in calls.items()}
    names = list(calls)
    failures = []

    def worker(w):
        try:
            for r in range(ROUNDS):
                # Each thread walks the calls in its own order, so that every pair overlaps.
                name = names[(w + r) % len(names)]
                got = calls[name](f"{w}_{r}")
                if got != want[name]:
                    failures.append((name, w, r, got))
        except Exception as e:  # noqa: BLE001 - recorded and asserted below
            failures.append(("raised", w, repr(e)))

    threads = [threading.Thread(target=worker, args=(w,)) for w in range(THREADS)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not failures, failures[:3]
    # No Python solver reached the listings.
    assert not [s for s in gyrobench.list_solvers() if s["id"].startswith("thread_rk4_")]


def test_one_name_in_two_threads_at_once_runs_each_its_own_function():
    # A name is a label: a second call with the same name while the first runs is judged with its
    # own function (RK4 declared order 3: the order rule fails it), and the first's result (RK4
    # declared order 4: passes) is unharmed.
    entered, release = threading.Event(), threading.Event()
    fixed = rk4_solve()
    first = {}

    def slow(rhs, t_span, x0, t_eval, **options):
        entered.set()
        release.wait(10)
        return fixed(rhs, t_span, x0, t_eval, dt=options["dt"])

    def run_first():
        first["rows"] = gyrobench.verify_solver(CASE, slow, "busy_name", kind="fixed_step", order=4)

    t = threading.Thread(target=run_first)
    t.start()
    assert entered.wait(10)
    try:
        second = gyrobench.verify_solver(CASE, rk4_solve(), "busy_name", kind="fixed_step", order=3)
    finally:
        release.set()
        t.join()
    assert {r["check"]: r["verdict"] for r in second}["order"] == "fail"
    assert {r["check"]: r["verdict"] for r in first["rows"]}["order"] == "pass"
