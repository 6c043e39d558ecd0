#!/usr/bin/env python3
"""The documents' commands and code, run: every fenced block of README.md, docs/python.md and
docs/extending.md carries a marker in the HTML comment on the line before it, and is checked by it:

  <!-- docs: run -->          its lines run by bash (set -e) in a scratch folder holding the
                              checkout's build/, examples/ and scripts/ (as links): each must exit 0
  <!-- docs: run slow -->     the same, only with --slow (minutes: ctest's docs.slow)
  <!-- docs: python -->       run by the build's Python with the module; a trailing comment
                              "# LINE" is output the block shows: each such line must be printed
  <!-- docs: session -->      an interactive session: the ">>> " lines run in one interpreter
  <!-- docs: synopsis -->     usage lines: each command's words and every --option it names must be
                              in that command's --help
  <!-- docs: not run: WHY --> listed with its reason (a command CI itself runs, or one that
                              installs into the system, which a test stages instead)

A block without a marker, or with an unknown one, fails: a new example is classified when it is
written.  Usage: docs_test.py SOURCE_DIR BUILD_DIR [--slow]"""
import os
import pathlib
import re
import subprocess
import sys
import tempfile

DOCS = ["README.md", "docs/python.md", "docs/extending.md"]
MARK = re.compile(r"<!--\s*docs:\s*(run slow|run|python|session|synopsis|not run:\s*(.+?))\s*-->")


def blocks(path):
    """(line number, marker or None, reason, text) of every fenced block."""
    lines = path.read_text().splitlines()
    out, i = [], 0
    while i < len(lines):
        if lines[i].startswith("```"):
            j = i + 1
            while j < len(lines) and not lines[j].startswith("```"):
                j += 1
            m = MARK.search(lines[i - 1]) if i > 0 else None
            kind = None if not m else ("not run" if m.group(1).startswith("not run") else m.group(1))
            out.append((i + 1, kind, m.group(2) if m else None, "\n".join(lines[i + 1:j])))
            i = j + 1
        else:
            i += 1
    return out


def scratch(src, build):
    d = pathlib.Path(tempfile.mkdtemp(prefix="gyro-docs-"))
    for name, target in (("build", build), ("examples", src / "examples"), ("scripts", src / "scripts")):
        (d / name).symlink_to(target)
    return d


def run_bash(text, src, build):
    d = scratch(src, build)
    r = subprocess.run(["bash", "-e", "-c", text], cwd=d, capture_output=True, text=True, check=False)
    subprocess.run(["rm", "-rf", str(d)], check=False)
    return None if r.returncode == 0 else f"exit {r.returncode}: {(r.stderr or r.stdout)[-600:]}"


def run_python(text, build, session=False):
    if session:
        text = "\n".join(l[4:] for l in text.splitlines() if l.startswith(">>> "))
    shown = [l[2:].strip() for l in text.splitlines() if l.startswith("# ")]
    r = subprocess.run([str(build / "gyrobench-python"), "-c", text], capture_output=True, text=True, check=False,
                       cwd=tempfile.gettempdir())
    if r.returncode != 0:
        return f"exit {r.returncode}: {r.stderr[-600:]}"
    printed = [l.strip() for l in r.stdout.splitlines()]
    missing = [s for s in shown if s not in printed]
    return f"the document shows {missing[0]!r}, the code printed {printed!r}" if missing else None


def check_synopsis(text, build):
    bad = []
    for line in text.splitlines():
        if not line.startswith("build/gyrobench "):
            continue
        words = line.split()[1:]
        cmd = []
        for w in words:
            if not re.fullmatch(r"[a-z][a-z-]*", w):
                break
            cmd.append(w)
        r = subprocess.run([str(build / "gyrobench"), *cmd, "--help"], capture_output=True, text=True, check=False)
        if r.returncode != 0:
            bad.append(f"'gyrobench {' '.join(cmd)} --help' exited {r.returncode}")
            continue
        for opt in sorted(set(re.findall(r"--[a-z][a-z0-9-]*", line))):
            if opt not in r.stdout:
                bad.append(f"'{line.split('[')[0].strip()}': {opt} is not in its --help")
    return "; ".join(bad) or None


def main():
    src, build = pathlib.Path(sys.argv[1]).resolve(), pathlib.Path(sys.argv[2]).resolve()
    slow = "--slow" in sys.argv[3:]
    fails, ran, listed = [], 0, []
    for doc in DOCS:
        for line, kind, why, text in blocks(src / doc):
            where = f"{doc}:{line}"
            if kind is None:
                fails.append(f"{where}: a block without a <!-- docs: ... --> marker")
                continue
            if kind == "not run":
                listed.append(f"{where}: not run: {why}")
                continue
            if (kind == "run slow") != slow:
                continue
            if kind in ("run", "run slow"):
                err = run_bash(text, src, build)
            elif kind in ("python", "session"):
                err = run_python(text, build, session=kind == "session")
            else:
                err = check_synopsis(text, build)
            ran += 1
            if err:
                fails.append(f"{where} ({kind}): {err}")
    for l in listed:
        print(l)
    for f in fails:
        print("FAIL:", f)
    print(f"docs: {ran} blocks run or checked, {len(listed)} listed as not run, {len(fails)} failed")
    return 1 if fails or ran == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
