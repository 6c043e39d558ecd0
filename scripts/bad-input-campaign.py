#!/usr/bin/env python3
"""The bad-input campaign, rerunnable: every case parameter of `gyrobench run` at extreme values
with several solvers, the ballistic calculator's options at extreme values, sweeps, and random
argument vectors.  Counts the three classes of the first campaign:

  * exit 0 with a non-finite number on stdout,
  * runs over 5 s that end in a failure (exit != 0),
  * files touched outside a command's own output (every run is made in an empty scratch folder
    and compared afterwards),

and the data-loss classes of the second (data_campaign.py beside this file): concurrent writers
on a sweep folder, damaged shards resumed, inputs named as outputs, near-simultaneous track
samples, devices and FIFOs as input files — each an "exit-0 loss" when a command exits 0 with
samples missing or repeated, a wrong summary, or an input overwritten; and the third's
(hostile_campaign.py): links planted in a sweep folder, over-long lines and over-cap GPX parses,
and the Python module under threads, SIGINT and NumPy's numbers.  Prints each class with its
first examples.  Usage: scripts/bad-input-campaign.py build/gyrobench [--random N] [--jobs J]
[--data-rounds R] [--quick] (--quick: the data classes and 200 random argument vectors only, as
CI runs it).  Exits 1 if any class is non-empty.  Needs only Python 3.
"""
import argparse
import concurrent.futures as cf
import json
import os
import random
import re
import shutil
import subprocess
import tempfile
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

NONFINITE = re.compile(r"(^|[^a-z_(])[-+]?(inf|nan|infinity)([^a-z_)]|$)", re.I | re.M)
VALUES = ["nan", "inf", "-inf", "0", "-1", "1e308", "-1e308", "1e-308", "5e-324", "1e10", "0.5"]


def snapshot(d):
    out = []
    for root, dirs, files in os.walk(d):
        for f in files + dirs:
            p = os.path.join(root, f)
            out.append((os.path.relpath(p, d), os.path.getsize(p) if os.path.isfile(p) else -1))
    return sorted(out)


def one(binary, args):
    scratch = tempfile.mkdtemp(prefix="gyro-campaign-")
    try:
        t0 = time.monotonic()
        try:
            p = subprocess.run([binary] + args, cwd=scratch, capture_output=True, timeout=60)
            rc, out = p.returncode, p.stdout.decode("utf-8", "replace")
        except subprocess.TimeoutExpired:
            rc, out = "timeout", ""
        dt = time.monotonic() - t0
        touched = snapshot(scratch)
        return args, rc, dt, bool(NONFINITE.search(out)), touched
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("binary")
    ap.add_argument("--random", type=int, default=2000)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--data-rounds", type=int, default=4)
    ap.add_argument("--quick", action="store_true")
    a = ap.parse_args()
    binary = os.path.abspath(a.binary)
    import data_campaign  # beside this script
    import hostile_campaign  # beside this script
    losses = data_campaign.run_all(binary, a.data_rounds)
    for name, found in losses.items():
        print(f"  data: {name}: {len(found)} exit-0 loss(es) {found[:3]}")
    hostile = hostile_campaign.run_all(binary, a.data_rounds)
    for name, found in hostile.items():
        print(f"  hostile: {name}: {len(found)} finding(s) {found[:3]}")
    losses.update(hostile)
    if a.quick:
        a.random = min(a.random, 200)
    listing = json.loads(subprocess.run([binary, "list", "--json"], capture_output=True, check=True).stdout)
    solvers = [s["id"] for s in listing["solvers"]]
    runs = []
    for c in ([] if a.quick else listing["cases"]):
        for p in c["parameters"]:
            for v in VALUES:
                for s in ("expm", "dopri5", "rk4", "rosenbrock4"):
                    runs.append(["run", c["id"], "--solver", s, "--set", f"{p['name']}={v}"])
        for s in solvers:
            for opt, v in (("--rtol", "0.999999"), ("--atol", "0"), ("--dt", "1e-16"), ("--dt", "10"), ("--dt", "1e300")):
                runs.append(["run", c["id"], "--solver", s, opt, v])
    for opt in () if a.quick else ("--s-nu", "--kr-nu2", "--tau-s-min", "--period-min", "--vm", "--sqrt-gR", "--g"):
        for v in VALUES:
            base = {"--s-nu": "1.73", "--kr-nu2": "2"}
            args = ["ballistic"]
            for k, d in base.items():
                if not (opt == k or (opt == "--tau-s-min" and k == "--s-nu") or (opt == "--period-min" and k == "--kr-nu2")):
                    args += [k, d]
            runs.append(args + [opt, v])
            runs.append(args + [opt, v, "--json"])
    for v in VALUES + ["4.5", "1e9"]:
        runs.append(["sweep", "ballistic-grid", "--points", v])
        runs.append(["sweep", "monte-carlo", "--case", "r6-schuler", "--samples", v])
    rng = random.Random(11)
    words = ["run", "verify", "list", "ballistic", "sweep", "report", "--solver", "--set", "--json", "--csv", "--dt",
             "--rtol", "--atol", "--case", "--out", "--bench", "--points", "--threads", "--samples", "r3-fixed-base",
             "m5-gyroframe-merkin", "r7-worst-case", "expm", "dopri5", "k=1e308", "T=0", "nan", "-1", "1e-308", "",
             "ballistic-grid", "monte-carlo", "--s-nu", "--kr-nu2", "--minimize-b", "2", "--help", "\u00e9", "a\u0001b"]
    for _ in range(a.random):
        argv = [rng.choice(words) for _ in range(rng.randint(1, 7))]
        if "report" in argv or "verify" in argv:  # long runs: keep them to the usage errors
            argv = [w for w in argv if w not in ("report", "verify")] or ["list"]
        runs.append(argv)
    nonfinite, slow_fail, touched, total = [], [], [], 0
    with cf.ThreadPoolExecutor(a.jobs) as ex:
        for args, rc, dt, nf, files in ex.map(lambda r: one(binary, r), runs):
            total += 1
            if rc == 0 and nf:
                nonfinite.append(args)
            if rc != 0 and dt > 5:
                slow_fail.append((args, rc, round(dt, 1)))
            allowed = {os.path.basename(args[i + 1]) for i, w in enumerate(args[:-1]) if w in ("--json", "--out")}
            extra = [f for f, _ in files if f.split(os.sep)[0] not in allowed]
            if extra:
                touched.append((args, extra[:3]))
    print(f"campaign: {total} runs")
    print(f"  exit 0 with a non-finite number on stdout: {len(nonfinite)} {nonfinite[:5]}")
    print(f"  over 5 s and then a failure: {len(slow_fail)} {slow_fail[:5]}")
    print(f"  files touched outside the command's output: {len(touched)} {touched[:5]}")
    return 1 if nonfinite or slow_fail or touched or any(losses.values()) else 0


if __name__ == "__main__":
    raise SystemExit(main())
