"""The data-loss classes of the bad-input campaign (bad-input-campaign.py runs them): each trial
is a command a user or a scheduler might run, and a finding is an exit 0 that lost or invented
data.  run_all(binary, rounds) returns {class: [findings]}; every trial runs in a scratch folder
of its own.  Random choices come from random.Random(seeded per round), so a finding reruns.
"""
import filecmp
import os
import random
import shutil
import subprocess
import tempfile
import time

MC = ["sweep", "monte-carlo", "--case", "r6-schuler", "--block", "25"]


def _run(binary, args, cwd, timeout=120):
    try:
        p = subprocess.run([binary] + args, cwd=cwd, capture_output=True, timeout=timeout)
        return p.returncode, p.stdout.decode("utf-8", "replace"), p.stderr.decode("utf-8", "replace")
    except subprocess.TimeoutExpired:
        return "timeout", "", ""


def _samples(d):
    lines = []
    for f in sorted(os.listdir(d)):
        if f.startswith("samples-") and f.endswith(".jsonl"):
            with open(os.path.join(d, f), "rb") as fh:
                lines += fh.read().splitlines()
    return sorted(lines)


def _reference(binary, root, n):
    ref = os.path.join(root, f"ref-{n}")
    if not os.path.exists(ref):
        _run(binary, MC + ["--samples", str(n), "--threads", "2", "--out", ref], root)
    return ref


def _same_sweep(a, b):
    return filecmp.cmp(os.path.join(a, "summary.json"), os.path.join(b, "summary.json"), shallow=False) and \
        _samples(a) == _samples(b)


def concurrent_writers(binary, root, rng, ref):
    """A sweep killed at a random moment, then two resumes at once: whichever exit 0 must leave
    the uninterrupted run's sample set and summary once the folder is finished."""
    d = os.path.join(root, f"cw-{rng.random():.6f}")
    args = MC + ["--samples", "3000", "--threads", "1", "--out", d]
    p = subprocess.Popen([binary] + args, cwd=root, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(rng.uniform(0.05, 0.4))
    p.kill()
    p.wait()
    resumes = [subprocess.Popen([binary] + args + ["--resume"], cwd=root, stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL) for _ in range(2)]
    codes = [r.wait() for r in resumes]
    rc, _, _ = _run(binary, args + ["--resume"], root)
    if rc == 0 and not _same_sweep(d, ref):
        return [f"two resumes exited {codes}, the last 0, and the folder differs from an uninterrupted run"]
    return []


def damaged_shards(binary, root, rng, ref):
    """A finished sweep's shard cut, padded, flipped, deleted or swapped, then --resume: exit 0
    must mean the uninterrupted run's sample set and summary."""
    d = os.path.join(root, f"ds-{rng.random():.6f}")
    shutil.copytree(ref, d)
    os.remove(os.path.join(d, "summary.json"))
    shards = sorted(f for f in os.listdir(d) if f.endswith(".jsonl"))
    f = os.path.join(d, rng.choice(shards))
    size = os.path.getsize(f)
    how = rng.choice(["cut", "pad", "flip", "delete", "line"])
    if how == "cut":
        os.truncate(f, rng.randrange(max(1, size)))
    elif how == "pad":
        with open(f, "ab") as fh:
            fh.write(b"\0" * rng.randint(1, 300))
    elif how == "flip" and size:
        with open(f, "r+b") as fh:
            fh.seek(rng.randrange(size))
            c = fh.read(1)
            fh.seek(-1, 1)
            fh.write(bytes([c[0] ^ (1 << rng.randrange(8))]))
    elif how == "delete":
        os.remove(f)
    else:  # a line of the file repeated at its end
        with open(f, "rb") as fh:
            lines = fh.read().splitlines(keepends=True)
        if lines:
            with open(f, "ab") as fh:
                fh.write(rng.choice(lines))
    rc, _, _ = _run(binary, MC + ["--samples", "3000", "--threads", "2", "--out", d, "--resume"], root)
    if rc == 0 and not _same_sweep(d, ref):
        return [f"{how} {os.path.basename(f)}: exit 0 and the folder differs from an uninterrupted run"]
    return []


def inputs_as_outputs(binary, root, rng, cases):
    """--json and --out naming the command's own input (the name itself, a link, a hard link):
    the input must be unchanged whatever the exit code."""
    d = os.path.join(root, f"io-{rng.random():.6f}")
    shutil.copytree(cases, d)
    case = os.path.join(d, "zigzag-20-20.toml")
    track = os.path.join(d, "tracks", "zigzag-20-20.csv")
    link = os.path.join(d, "link.csv")
    os.symlink(track, link)
    target = rng.choice([case, track, link])
    before = {p: open(p, "rb").read() for p in (case, track)}
    args = rng.choice([["verify", "--case-file", case, "--solver", "expm", "--json", target],
                       ["sweep", "case", "--case-file", case, "--vary", "s=0.004:0.02:2", "--json", target],
                       ["study", case, "--out", os.path.dirname(target), "--solver", "expm", "--repetitions", "1"]])
    rc, _, _ = _run(binary, args, d)
    changed = [p for p, b in before.items() if not os.path.exists(p) or open(p, "rb").read() != b]
    return [f"{' '.join(args[:2])} ... {os.path.basename(target)}: exit {rc}, {changed} changed"] if changed else []


def near_samples(binary, root, rng, case_text):
    """Two track samples a random 1e-16..1e-3 s apart with a 90-degree turn between: refused
    naming the file and line, or run — never exit 0 with the turn lost (expm against dopri5)."""
    d = os.path.join(root, f"ns-{rng.random():.6f}")
    os.makedirs(d)
    gap = 10 ** rng.uniform(-16, -3)
    with open(os.path.join(d, "t.csv"), "w") as fh:
        fh.write(f"t_s,speed,course_deg\n0,5,0\n100,5,0\n{100 + gap!r},5,90\n600,5,90\n")
    with open(os.path.join(d, "c.toml"), "w") as fh:
        fh.write(case_text.replace("TRACK", "t.csv"))
    found = []
    rc, _, err = _run(binary, ["run", "--case-file", "c.toml", "--solver", "expm", "--json"], d)
    if rc == 2 and "t.csv:4:" not in err:
        found.append(f"gap {gap:.3g} s refused without file:line: {err.strip()[:120]}")
    if rc == 0:  # the turn kept: dopri5's accuracy against expm (its other rules are not this class's)
        _, out, _ = _run(binary, ["verify", "--case-file", "c.toml", "--solver", "dopri5"], d)
        bad = [ln for ln in out.splitlines() if " accuracy " in ln and "FAIL" in ln]
        if bad:
            found.append(f"gap {gap:.3g} s: expm ran, dopri5 disagrees: {bad[0].split('FAIL')[-1].strip()}")
    return found


def devices(binary, root, rng, case_text):
    """A device or a FIFO named as a case file or a track: refused promptly (exit 2), no hang."""
    d = os.path.join(root, f"dv-{rng.random():.6f}")
    os.makedirs(d)
    fifo = os.path.join(d, "fifo")
    os.mkfifo(fifo)
    name = rng.choice(["/dev/zero", "/dev/null", "/dev/urandom", fifo])
    if rng.random() < 0.5:
        args = ["run", "--case-file", name, "--solver", "expm"]
    else:
        with open(os.path.join(d, "c.toml"), "w") as fh:
            fh.write(case_text.replace("TRACK", name))
        args = ["run", "--case-file", "c.toml", "--solver", "expm"]
    rc, _, err = _run(binary, args, d, timeout=30)
    return [] if rc == 2 else [f"{' '.join(args)}: exit {rc} ({err.strip()[:100]})"]


def run_all(binary, rounds):
    src = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    cases = os.path.join(src, "examples", "cases")
    case_text = "\n".join(['id = "c"', 'title = "c"', "[instrument]", "s = 0.01", "free_period_min = 5",
                           "k = 0.02", "[manoeuvre]", 'track = "TRACK"',
                           # samples 100 s and more apart: interpolated, not refused as gaps
                           'gaps = "linear"', "[output]", "t_end_s = 600", ""])
    root = tempfile.mkdtemp(prefix="gyro-data-campaign-")
    try:
        ref = _reference(binary, root, 3000)
        found = {name: [] for name in ("concurrent writers", "damaged shards", "inputs named as outputs",
                                       "near-simultaneous samples", "devices")}
        for r in range(rounds):
            rng = random.Random(1000 + r)
            found["concurrent writers"] += concurrent_writers(binary, root, rng, ref)
            for _ in range(3):
                found["damaged shards"] += damaged_shards(binary, root, rng, ref)
                found["inputs named as outputs"] += inputs_as_outputs(binary, root, rng, cases)
                found["near-simultaneous samples"] += near_samples(binary, root, rng, case_text)
                found["devices"] += devices(binary, root, rng, case_text)
        return found
    finally:
        shutil.rmtree(root, ignore_errors=True)
