#!/usr/bin/env python3
"""Lists the numbered equations of the two papers' seeds (machine-read text, LaTeX fragments):
every display ending in "(N.M)$$", in order of first appearance.

  scripts/scan-equations.py ROITENBERG.txt MERKIN.txt           prints "paper<TAB>equation" rows
  scripts/scan-equations.py --check cases/equations.tsv R M  exits 1 unless the inventory (the
                                                             table gyrobench compiles in) lists
                                                             exactly these, in this order

The inventory (cases/equations.tsv: paper, equation, reason, separated by tabs) is built from
this scan; the reasons beside each equation are written there by hand."""
import re
import sys

PAPERS = ("Roitenberg (1943)", "Merkin (1963)")


def scan(path):
    seen = []
    with open(path, encoding="utf-8") as f:
        for m in re.finditer(r"\((\d+\.\d+)\)\s*\$\$", f.read()):
            if m.group(1) not in seen:
                seen.append(m.group(1))
    return seen


def main(argv):
    check = None
    if argv and argv[0] == "--check":
        check, argv = argv[1], argv[2:]
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    rows = [(p, e) for p, path in zip(PAPERS, argv) for e in scan(path)]
    if check is None:
        for p, e in rows:
            print(f"{p}\t({e})")
        return 0
    listed = []
    with open(check, encoding="utf-8") as f:
        lines = [line.rstrip("\n") for line in f if line.strip() and not line.startswith("#")]
    for line in lines[1:]:  # after the header row
        paper, equation = (line.split("\t") + ["", ""])[:2]
        m = re.fullmatch(r"\((\d+\.\d+)\)", equation)
        listed.append((paper, m.group(1) if m else equation))
    if listed != rows:
        missing = [r for r in rows if r not in listed]
        extra = [r for r in listed if r not in rows]
        print(f"{check}: the inventory differs from the seeds: missing {missing}, not in the seeds {extra}",
              file=sys.stderr)
        return 1
    print(f"{check}: {len(rows)} equations, as in the seeds")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
