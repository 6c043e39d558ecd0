#!/usr/bin/env python3
"""Compare gyrobench's reading of GPX files with gpxpy's, interval by interval.

For each NAME.gpx here, NAME.speeds.csv (make_expected.py) holds gpxpy's speed over each interval
between consecutive timed points of a segment, at the interval's midpoint.  gyrobench's samples
(`gyrobench track NAME.gpx --csv`, gaps crossed linearly so none is refused or inserted) are
put on the file's clock (the summary's t = 0) and must be the same intervals, each with the same
speed within what separates the two computations: gyrobench takes the geodesic on the WGS84
ellipsoid (GeographicLib), gpxpy a flat-earth step on a sphere of WGS84's equatorial radius a.
The ellipsoid's radii of curvature lie between a(1 - e^2) (the meridian's at the equator) and
a/sqrt(1 - e^2) (the prime vertical's at the pole), so the two distances differ by at most
e^2 = 0.0067 of either: the tolerance is 0.0068 relative (e^2 = 0.00669438, WGS84).

Usage: compare_gpxpy.py GYROBENCH DIR.  Exit 1 when an interval is missing, extra, or its
speed differs by more.
"""
import datetime as dt
import pathlib
import subprocess
import sys

REL_TOL = 0.0068


def iso(text):
    return dt.datetime.fromisoformat(text.replace("Z", "+00:00")).timestamp()


def main(exe, folder):
    bad = 0
    for gpx in sorted(pathlib.Path(folder).glob("*.gpx")):
        want = {}
        for line in gpx.with_suffix(".speeds.csv").read_text().splitlines()[1:]:
            _, _, t, v = line.split(",")
            want[round(iso(t), 3)] = float(v)
        r = subprocess.run([exe, "track", str(gpx), "--csv", "--gaps", "linear", "--max-gap-s", "1e9"],
                           capture_output=True, text=True)
        if r.returncode != 0:
            print(f"{gpx.name}: FAIL: gyrobench exited {r.returncode}: {r.stderr.strip()}")
            bad += 1
            continue
        t0 = next(line.split()[3] for line in r.stderr.splitlines() if line.startswith("t = 0"))
        base = iso(t0)
        got = {}
        for line in r.stdout.splitlines()[1:]:
            t, v = line.split(",")[:2]
            got[round(base + float(t), 3)] = float(v)
        missing, extra = sorted(set(want) - set(got)), sorted(set(got) - set(want))
        worst = max((abs(got[t] - want[t]) / max(want[t], 1e-9) for t in want if t in got and want[t] > 0), default=0)
        zero_bad = [t for t in want if t in got and want[t] == 0 and got[t] > 1e-9]
        ok = not missing and not extra and worst <= REL_TOL and not zero_bad
        bad += not ok
        print(f"{gpx.name}: {'ok' if ok else 'FAIL'}: {len(got)} intervals, gpxpy {len(want)}; "
              f"missing {len(missing)}, extra {len(extra)}; largest relative speed difference {worst:.2e} "
              f"(tolerance {REL_TOL})")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
