# Ctrl-C reaches long C++ work: a verify() of a 4-hour recorded voyage (every solver, about 5 s
# here) is stopped by SIGINT sent half a second in, and raises KeyboardInterrupt instead of
# returning its document; the module works as before afterwards.  Without interruption points
# Python runs its handler only once the call has returned, so the exception alone proves
# nothing: what is asserted is that the interrupted call ended in less than half the time of
# the whole call, measured in the same test (here about 0.5 s against 5 s, a margin of 5).
import os
import signal
import threading
import time

import pytest

import gyrobench
from four_hour_voyage import write_four_hour_case  # benchmarks/python, on the path by conftest


@pytest.fixture(scope="module")
def four_hour_case(tmp_path_factory):
    return gyrobench.Case.from_file(write_four_hour_case(str(tmp_path_factory.mktemp("voyage"))))


def _interrupt_after(seconds):
    timer = threading.Timer(seconds, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    return timer


def _seconds(f):
    start = time.monotonic()
    f()
    return time.monotonic() - start


def test_sigint_stops_a_long_verify(four_hour_case):
    whole = _seconds(lambda: gyrobench.verify(four_hour_case))
    timer = _interrupt_after(0.5)
    start = time.monotonic()
    try:
        with pytest.raises(KeyboardInterrupt):
            gyrobench.verify(four_hour_case)
    finally:
        timer.cancel()
    interrupted = time.monotonic() - start
    assert interrupted < 0.5 * whole, (interrupted, whole)
    # Nothing left half-done: the case verifies with one solver as in a fresh call.
    rows = gyrobench.verify(four_hour_case, "expm")["checks"]
    assert rows and all(r["verdict"] != "fail" for r in rows), rows


def test_sigint_stops_a_long_run_of_a_python_solver(four_hour_case):
    # The Python solver's own loop hears the signal (Python runs its handler between bytecodes);
    # the KeyboardInterrupt goes through gyrobench unchanged, not as a failed solve.
    def slow(rhs, t_span, x0, t_eval, **options):
        time.sleep(60)

    timer = _interrupt_after(0.5)
    try:
        with pytest.raises(KeyboardInterrupt):
            gyrobench.verify_solver(four_hour_case, slow, "sleeps", kind="adaptive")
    finally:
        timer.cancel()


def test_a_handler_of_the_users_own_raises_its_own_exception(four_hour_case):
    class Stop(Exception):
        pass

    def handler(signum, frame):
        raise Stop("asked to stop")

    previous = signal.signal(signal.SIGINT, handler)
    timer = _interrupt_after(0.5)
    try:
        with pytest.raises(Stop, match="asked to stop"):
            gyrobench.verify(four_hour_case)
    finally:
        timer.cancel()
        signal.signal(signal.SIGINT, previous)


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), 0.0, -1.0, 11.0])
def test_timing_batches_are_bounded(bad):
    # A batch of nan or inf seconds never ended; 0 or less times nothing.
    with pytest.raises(ValueError, match="min_batch_seconds: expected a number in \\(0, 10\\] s"):
        gyrobench._cpp_seconds("r3-fixed-base", "rk4", "solve", 3, min_batch_seconds=bad)
