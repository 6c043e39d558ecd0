"""The third campaign's classes, rerunnable (bad-input-campaign.py runs them): links planted in a
sweep folder, lines and GPX parses over what a reader may hold, and — where the Python module was
built (build/gyrobench-python beside the binary) — the module under threads, SIGINT and NumPy's
numbers (campaign_python.py).  Each returns a list of findings, each a one-line description:

  * links: a sweep that exits 0, or changes or creates what a planted link points to;
  * memory: a long line or an over-cap GPX that is not refused naming its line or the cap
    (exit 2), or that ends in anything but a one-line message;
  * python: a result under threads that differs from the single-threaded one, a crash, a
    SIGINT not heard within 5 s, a NumPy number refused or giving another result, a cast message
    of pybind11's.
"""
import os
import random
import select
import shutil
import signal
import subprocess
import tempfile
import time

SWEEP = ["sweep", "ballistic-grid", "--points", "16", "--block", "4"]
SWEEP_FILES = ["sweep.lock", "ranks.lock", "sweep.json", "summary.json", "blocks-00000.jsonl", "samples-00000.jsonl"]


def _run(cmd, cwd, timeout=120):
    try:
        p = subprocess.run(cmd, cwd=cwd, capture_output=True, timeout=timeout)
        return p.returncode, p.stdout.decode("utf-8", "replace"), p.stderr.decode("utf-8", "replace")
    except subprocess.TimeoutExpired:
        return "timeout", "", ""


def links(binary, root, rng):
    """A link under one of the names a sweep makes, to a file of the user's or to nowhere, in a
    new folder or a finished one resumed: refused, the target untouched and not created."""
    d = os.path.join(root, f"ln-{rng.random():.6f}")
    os.makedirs(d)
    victim, nowhere = os.path.join(d, "victim"), os.path.join(d, "nowhere")
    with open(victim, "w") as f:
        f.write("mine\n")
    folder = os.path.join(d, "sweep")
    resume = rng.random() < 0.5
    name = rng.choice(SWEEP_FILES if resume else SWEEP_FILES[:2])
    if resume:
        _run([binary] + SWEEP + ["--out", folder], d)
        if os.path.lexists(os.path.join(folder, name)):
            os.remove(os.path.join(folder, name))
    else:
        os.makedirs(folder)
    target = victim if rng.random() < 0.5 else nowhere
    os.symlink(target, os.path.join(folder, name))
    args = SWEEP + ["--out", folder] + (["--resume"] if resume else [])
    rc, _, err = _run([binary] + args, d)
    found = []
    if rc != 2 or "is a symbolic link" not in err:
        found.append(f"{name} -> {os.path.basename(target)}: exit {rc} ({err.strip()[:100]})")
    with open(victim) as f:
        if f.read() != "mine\n":
            found.append(f"{name}: the link's target was written")
    if os.path.lexists(nowhere):
        found.append(f"{name}: a dangling link's target was created")
    return found


def memory(binary, root, rng):
    """A CSV or NMEA line of 1 to 3 MiB without a newline, or a GPX under a cap below its parse:
    exit 2 with one line naming the line or the cap."""
    d = os.path.join(root, f"mem-{rng.random():.6f}")
    os.makedirs(d)
    kind = rng.choice(["csv", "nmea", "gpx"])
    if kind == "gpx":
        n = rng.randint(5000, 20000)
        with open(os.path.join(d, "t.gpx"), "w") as f:
            f.write('<?xml version="1.0"?>\n<gpx version="1.1" creator="c"><trk><trkseg>\n')
            for i in range(n):
                f.write('<trkpt lat="%.7f" lon="5"><time>2026-12-18T%02d:%02d:%02dZ</time></trkpt>\n'
                        % (60 + i * 1e-6, i // 3600, i // 60 % 60, i % 60))
            f.write("</trkseg></trk></gpx>\n")
        mib = max(1, os.path.getsize(os.path.join(d, "t.gpx")) * 3 // (1 << 20))  # half what the parse needs
        with open(os.path.join(d, "c.toml"), "w") as f:
            f.write("\n".join(['id = "m"', "[instrument]", "s = 0.01", "k = 0.02", "r = 0.02", "[manoeuvre]",
                               'track = "t.gpx"', f"track_max_mib = {mib}", "[output]", "t_end_s = 1000", ""]))
        args, want = ["run", "--case-file", "c.toml", "--solver", "expm"], "its parse would hold more than"
    else:
        body = ("t_s,speed,course_deg\n0,5,0\n" if kind == "csv" else "") + rng.choice("9,$") * rng.randint(1 << 20, 3 << 20)
        with open(os.path.join(d, f"t.{kind}"), "w") as f:
            f.write(body + ("\n" if rng.random() < 0.5 else ""))
        args, want = ["track", f"t.{kind}"], "a line longer than 1 MiB"
    rc, _, err = _run([binary] + args, d)
    ok = rc == 2 and want in err and err.count("\n") == 1
    return [] if ok else [f"{kind}: exit {rc} ({err.strip()[:120]})"]


def python_classes(binary, rounds):
    """campaign_python.py in the module's interpreter: threads and NumPy numbers in one process,
    then SIGINT sent to a second one a random 0.3 to 2 s into a long verify()."""
    launcher = os.path.join(os.path.dirname(binary), "gyrobench-python")
    if not os.path.exists(launcher):
        print("  python: not run (no Python module beside the binary: built with GYRO_WITH_PYTHON=OFF?)")
        return {}
    here = os.path.dirname(os.path.abspath(__file__))
    script = os.path.join(here, "campaign_python.py")
    found = {"python threads": [], "python numbers": [], "python signals": []}
    root = tempfile.mkdtemp(prefix="gyro-py-campaign-")
    try:
        rc, out, err = _run([launcher, script, "threads-numbers", str(rounds)], root, timeout=600)
        for line in out.splitlines():
            if line.startswith("FINDING "):
                kind, text = line[len("FINDING "):].split(" ", 1)
                found[f"python {kind}"].append(text)
        if rc != 0:
            found["python threads"].append(f"the process ended with {rc}: {err.strip()[-200:]}")
        rng = random.Random(7)
        for _ in range(rounds):
            delay = rng.uniform(0.3, 2.0)
            p = subprocess.Popen([launcher, script, "sigint", root], cwd=root, stdout=subprocess.PIPE,
                                 stderr=subprocess.PIPE, text=True)
            ready = p.stdout.readline()  # "ready": the case is built, verify() starts
            time.sleep(delay)
            sent = time.monotonic()
            p.send_signal(signal.SIGINT)
            # The child's answer line, waited for at most 5 s: the bound is a second.
            answer = p.stdout.readline() if select.select([p.stdout], [], [], 5)[0] else ""
            heard = time.monotonic() - sent
            if not answer:
                p.kill()
                found["python signals"].append(f"after {delay:.1f} s: still running 5 s after SIGINT")
            elif answer.strip() != "interrupted":
                found["python signals"].append(f"after {delay:.1f} s: {answer.strip()[:80]} ({ready.strip()})")
            elif heard > 1.0:
                found["python signals"].append(f"after {delay:.1f} s: heard {heard:.2f} s after the signal")
            _, err = p.communicate()
            if answer and p.returncode != 0:
                found["python signals"].append(f"after {delay:.1f} s: exit {p.returncode} {err.strip()[-120:]}")
        return found
    finally:
        shutil.rmtree(root, ignore_errors=True)


def run_all(binary, rounds):
    root = tempfile.mkdtemp(prefix="gyro-hostile-campaign-")
    try:
        found = {"links": [], "memory": []}
        for r in range(rounds):
            rng = random.Random(2000 + r)
            for _ in range(3):
                found["links"] += links(binary, root, rng)
                found["memory"] += memory(binary, root, rng)
        found.update(python_classes(binary, rounds))
        return found
    finally:
        shutil.rmtree(root, ignore_errors=True)
