#!/usr/bin/env python3
"""Write what gpxpy reads from each GPX file here: NAME.speeds.csv, one row per interval between
two consecutive timed points of a segment: gpxpy's distance over ground (GPXTrackPoint.distance_2d;
its speed_between takes the 3D distance where there are elevations, a speed the vertical's model
does not have) over the seconds between them (time_difference; an interval of no time gives no
speed), with the interval's track and segment, its midpoint time and its speed in m/s.

Run with gpxpy installed (Debian: apt-get install python3-gpxpy; written with gpxpy 1.5.0):
    python3 make_expected.py NAME.gpx ...
The tests (compare_gpxpy.py) read the CSVs and do not need gpxpy.
"""
import datetime as dt
import sys

import gpxpy


def main(files):
    for name in files:
        with open(name, encoding="utf-8") as f:
            gpx = gpxpy.parse(f)
        rows = ["track,segment,t_mid,speed_mps"]
        for ti, track in enumerate(gpx.tracks):
            for si, seg in enumerate(track.segments):
                timed = [p for p in seg.points if p.time is not None]
                for a, b in zip(timed, timed[1:]):
                    seconds = b.time_difference(a)
                    if not seconds:
                        continue
                    v = b.distance_2d(a) / seconds
                    mid = a.time + (b.time - a.time) / 2
                    rows.append(f"{ti},{si},{mid.astimezone(dt.timezone.utc).isoformat()},{v!r}")
        with open(name[:-4] + ".speeds.csv", "w") as out:
            out.write("\n".join(rows) + "\n")


if __name__ == "__main__":
    main(sys.argv[1:])
