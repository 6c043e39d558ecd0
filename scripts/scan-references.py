#!/usr/bin/env python3
"""Lists the cross-references of the two papers' seeds (machine-read text): every reference the
text makes to a numbered equation "(N.M)" (not the label ending a display), to a section
("п. N", "пп. N и M"), to a figure ("фиг. N"; not the caption line "Фиг. N.") and to a table
("табл. N"), in order, each
with the section it stands in and its words around it.

  scripts/scan-references.py ROITENBERG.txt MERKIN.txt
      prints "paper<TAB>id<TAB>section<TAB>reference<TAB>context" rows; id is the reference and its
      occurrence in the paper ("(2.12)#3": the third reference to (2.12))
  scripts/scan-references.py --check cases/cross_references.tsv ROITENBERG.txt MERKIN.txt
      exits 1 unless the inventory has exactly one row for each (paper, id) of the scan, in order

The verdicts and uses in cases/cross_references.tsv are written there by hand."""
import re
import sys

PAPERS = ("Roitenberg (1943)", "Merkin (1963)")
# An equation reference, a range's two ends each count; a display's own label is followed by $$.
EQUATION = re.compile(r"\((\d+\.\d+)\)")
# "п. 6", "пп. 4 и 5" (not "вып. 3" of the bibliography), "фиг. 4", "фиг. 9 и 10".
SECTION = re.compile(r"(?<![А-Яа-яЁё])(пп?)\.\s*(\d+)(?:\s*(?:и|,)\s*(\d+))?")
FIGURE = re.compile(r"(?<![А-Яа-яЁё])([Фф]иг)\.\s*(\d+)(?:\s*(?:и|,)\s*(\d+))?")
TABLE = re.compile(r"(?<![А-Яа-яЁё])(табл)\.\s*(\d+)()")
# A section of Roitenberg starts a paragraph with "N. " (the text says "В п. N"); Merkin's with "§ N.".
HEADER = re.compile(r"(?m)^(?:§\s*)?(\d)\.\s+[А-ЯA-Z]")


def references(text):
    bibliography = text.find("ЛИТЕРАТУРА")
    if bibliography < 0:
        bibliography = len(text)
    headers = [(m.start(), m.group(1)) for m in HEADER.finditer(text)]
    found = []
    for m in EQUATION.finditer(text):
        if m.start() < bibliography and not re.match(r"\s*\$\$", text[m.end():m.end() + 6]):
            found.append((m.start(), f"({m.group(1)})"))
    for pattern, kind in ((SECTION, "п."), (FIGURE, "фиг."), (TABLE, "табл.")):
        for m in pattern.finditer(text):
            if m.start() >= bibliography:
                continue
            line_start = text.rfind("\n", 0, m.start()) + 1
            line_end = text.find("\n", m.end())
            line = text[line_start:line_end if line_end >= 0 else len(text)].strip()
            if kind == "фиг." and re.fullmatch(r"[Фф]иг\.\s*\d+\.?", line):
                continue  # the figure's own place in the text
            for n in (m.group(2), m.group(3)):
                if n:
                    found.append((m.start(), f"{kind} {n}"))
    found.sort(key=lambda f: f[0])
    seen = {}
    rows = []
    for pos, ref in found:
        seen[ref] = seen.get(ref, 0) + 1
        n = next((n for p, n in reversed(headers) if p <= pos), None)
        section = "§" + n if n else "introduction"
        context = " ".join(text[max(0, pos - 90):pos + len(ref) + 50].split()).replace("\t", " ")
        rows.append((f"{ref}#{seen[ref]}", section, ref, context))
    return rows


def main(argv):
    check = None
    if argv and argv[0] == "--check":
        check, argv = argv[1], argv[2:]
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    rows = []
    for paper, path in zip(PAPERS, argv):
        with open(path, encoding="utf-8") as f:
            rows += [(paper,) + r for r in references(f.read())]
    if check is None:
        for r in rows:
            print("\t".join(r))
        return 0
    with open(check, encoding="utf-8") as f:
        listed = [tuple(line.rstrip("\n").split("\t")[:2]) for line in f if line.strip() and not line.startswith("#")]
    listed = listed[1:]  # the header row
    want = [(r[0], r[1]) for r in rows]
    if listed != want:
        missing = [r for r in want if r not in listed]
        extra = [r for r in listed if r not in want]
        print(f"{check}: the inventory differs from the seeds: missing {missing[:10]} ({len(missing)}), "
              f"not in the seeds {extra[:10]} ({len(extra)})", file=sys.stderr)
        return 1
    print(f"{check}: {len(rows)} cross-references, as in the seeds")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
