#!/usr/bin/env python3
"""Compare gyrobench's reading of NMEA 0183 logs with gpsd's, sample by sample.

gpsd's regression suite (test/daemon/ in https://gitlab.com/gpsd/gpsd) holds receiver logs
(NAME.log) and what gpsd reports for them (NAME.log.chk: one JSON object a line, the TPV reports
carrying time, speed in m/s and track in degrees true).  For each log this reads the samples
`gyrobench track LOG --csv` writes (the course as given: --hold-course-below-speed 0; gaps
crossed linearly, so no sample is inserted), puts them on gpsd's clock (the summary's t = 0)
and compares each with gpsd's TPV at the same time:

  speed: within 0.0006 m/s (gpsd prints speed to 3 decimals, half a unit 0.0005 m/s; a knot
         value with 3 decimals times 1852/3600 rounds within 3e-4 m/s more: the 1e-4 margin);
  time:  a sample with no TPV at its time is `unmatched`; one whose speed matches the TPV one
         epoch later or earlier and not its own is an `epoch shift`.

Usage: compare_gpsd.py GYROBENCH DIR [NAME ...] [--expect FILE]

Prints one row per log: samples read, compared, the largest speed and course differences,
unmatched and shifted samples, or why the log was not read.  With --expect FILE (lines
"NAME  verdict  why"), exits 1 when a log's verdict differs from the expected one.
"""
import datetime as dt
import json
import math
import pathlib
import re
import subprocess
import sys

SPEED_TOL = 6e-4  # m/s: gpsd's 3 decimals (5e-4) plus a 3-decimal knot value's conversion (1e-4)
COURSE_TOL = 0.006  # degrees: gpsd prints track to 4 decimals; NMEA's COG has 1 to 3 (both rounded)
TIME_TOL = 1e-3  # s: gpsd's times are printed to the millisecond


def iso(text):
    text = text.rstrip("Z")
    if "." in text:
        whole, frac = text.split(".")
    else:
        whole, frac = text, "0"
    t = dt.datetime.strptime(whole, "%Y-%m-%dT%H:%M:%S").replace(tzinfo=dt.timezone.utc)
    return t.timestamp() + float("0." + frac)


def expected_tpvs(log):
    """gpsd's TPVs for a log: from its .chk, or from the .tpv.csv these tests keep instead (the
    .chk's TPV time, speed and track, written by --write-tpv)."""
    chk = log.with_name(log.name + ".chk")
    if chk.exists():
        return gpsd_tpvs(chk)
    csv = log.with_suffix(".tpv.csv")
    out = {}
    if csv.exists():
        for line in filter(None, csv.read_text().splitlines()[1:]):
            t, speed, track = line.split(",")
            out.setdefault(round(iso(t), 3), []).append((float(speed), float(track) if track else None))
    return out


def tpv_reports(chk):
    """The TPV reports of a .chk (one JSON object a line) that have a time and a speed."""
    for line in chk.read_text(errors="replace").splitlines():
        if '"TPV"' not in line:
            continue
        try:
            o = json.loads(line)
        except ValueError:
            continue
        if o.get("class") == "TPV" and "time" in o and "speed" in o:
            yield o


def write_tpv_csv(log):
    rows = []
    for o in tpv_reports(log.with_name(log.name + ".chk")):
        row = f"{o['time']},{o['speed']},{'' if o.get('track') is None else o['track']}"
        if row not in rows:
            rows.append(row)
    log.with_suffix(".tpv.csv").write_text("time,speed_mps,track_deg\n" + "\n".join(rows) + "\n")


def gpsd_tpvs(chk):
    """{time: [(speed, track), ...]} of the TPV reports with a time and a speed (gpsd may report
    one time more than once: a cycle's sentences each complete the fix)."""
    out = {}
    for o in tpv_reports(chk):
        out.setdefault(round(iso(o["time"]), 3), []).append((o["speed"], o.get("track")))
    return out


WEEKS_1024 = 1024 * 7 * 86400  # s: the GPS week number's rollover, which gpsd misplaces on some logs


def has_velocity_sentence(log):
    """Whether the log holds an RMC or VTG with a right checksum (else it is a binary protocol's
    log, SiRF, UBX, TSIP and the like, that gpsd decodes and an NMEA reader does not)."""
    for m in re.finditer(rb"\$([A-Z]{2}(?:RMC|VTG),[^*$\r\n]*)\*([0-9A-Fa-f]{2})", log.read_bytes()):
        x = 0
        for b in m.group(1):
            x ^= b
        if x == int(m.group(2), 16):
            return True
    return False


def gyrobench_samples(exe, log):
    r = subprocess.run([exe, "track", str(log), "--csv", "--gaps", "linear"],
                       capture_output=True, text=True, errors="replace")
    if r.returncode != 0:
        return None, r.stderr.strip().splitlines()[-1] if r.stderr.strip() else f"exit {r.returncode}"
    t0 = None
    for line in r.stderr.splitlines():
        if line.startswith("t = 0"):
            t0 = line.split(None, 3)[3].split()[0]
    rows = []
    lines = r.stdout.splitlines()
    head = lines[0].split(",")
    for line in lines[1:]:
        cells = dict(zip(head, line.split(",")))
        rows.append((float(cells["t_s"]), float(cells["speed"]), float(cells["course_deg"])))
    return (t0, rows, r.stderr), None


def compare(exe, log):
    tpv = expected_tpvs(log)
    if not has_velocity_sentence(log):
        return {"name": log.stem, "tpv": len(tpv), "no_velocity": True}
    got, why = gyrobench_samples(exe, log)
    row = {"name": log.stem, "tpv": len(tpv)}
    if got is None:
        row["refused"] = why
        return row
    t0, rows, summary = got
    row.update(read=len(rows), compared=0, dspeed=0.0, dcourse=0.0, unmatched=0, shifted=0)
    if t0 is None or not t0[:4].isdigit():
        row["no_date"] = True
        return row
    base = iso(t0)
    # gpsd dates some logs 1024 weeks late (a GPS week rollover it resolves wrongly): compared at
    # the same time of day when no time matches and one rollover does.
    if tpv and not any(round(base + t, 3) in tpv for t, _, _ in rows):
        for k in (1, 2, -1):
            if any(round(base + k * WEEKS_1024 + t, 3) in tpv for t, _, _ in rows):
                base += k * WEEKS_1024
                row["gpsd_weeks_late"] = 1024 * k
                break
    times = sorted(tpv)
    for t, speed, course in rows:
        at = round(base + t, 3)
        mine = tpv.get(at)
        if mine is None:
            row["unmatched"] += 1
            continue
        row["compared"] += 1
        # The TPV of that time closest to the sample (gpsd's reports of one time may differ as the
        # cycle's sentences complete the fix).
        best = min(mine, key=lambda r: abs(r[0] - speed))
        ds = abs(best[0] - speed)
        row["dspeed"] = max(row["dspeed"], ds)
        if best[1] is not None and speed > 0.5:
            dc = abs((best[1] - course + 180) % 360 - 180)
            row["dcourse"] = max(row["dcourse"], dc)
        if ds > SPEED_TOL:
            i = times.index(at)
            near = [times[j] for j in (i - 1, i + 1) if 0 <= j < len(times)]
            shifted = any(abs(r[0] - speed) <= SPEED_TOL for n in near for r in tpv[n])
            row["shifted"] += shifted
            row.setdefault("worst", []).append((at - base, speed, [r[0] for r in mine], shifted))
    return row


def verdict(row):
    if row.get("no_velocity"):
        return "no-velocity"
    if "refused" in row:
        return "none-either" if row["tpv"] == 0 and "no usable sentence" in row["refused"] else "refused"
    if row.get("no_date"):
        return "no-date"
    if row["compared"] == 0:
        return "none-compared"
    if row["shifted"]:
        return "shifted"
    if row["dspeed"] > SPEED_TOL or row["dcourse"] > COURSE_TOL:
        return "differs"
    return "agrees"


def main(argv):
    expect_file = None
    if "--expect" in argv:
        i = argv.index("--expect")
        expect_file = pathlib.Path(argv[i + 1])
        argv = argv[:i] + argv[i + 2:]
    if "--write-tpv" in argv:  # DIR NAME...: each NAME.log.chk's TPVs as NAME.tpv.csv
        i = argv.index("--write-tpv")
        for n in argv[i + 2:]:
            write_tpv_csv(pathlib.Path(argv[i + 1]) / (n + ".log"))
        return 0
    exe, folder, names = argv[1], pathlib.Path(argv[2]), argv[3:]
    logs = [folder / (n + ".log") for n in names] if names else sorted(folder.glob("*.log"))
    expected = {}
    if expect_file:
        for line in expect_file.read_text().splitlines():
            if line.strip() and not line.startswith("#"):
                name, v = line.split()[:2]
                expected[name] = v
    bad = 0
    for log in logs:
        row = compare(exe, log)
        v = verdict(row)
        if row.get("no_velocity"):
            text = f"no RMC or VTG with a right checksum (gpsd: {row['tpv']} TPVs with a speed)"
        elif "refused" in row:
            text = f"refused: {row['refused']}"
        else:
            text = (f"read {row['read']} compared {row['compared']}/{row['tpv']} dspeed {row['dspeed']:.2g} "
                    f"dcourse {row['dcourse']:.2g} unmatched {row['unmatched']} shifted {row['shifted']}")
            if "gpsd_weeks_late" in row:
                text += f" (gpsd's dates {row['gpsd_weeks_late']} weeks late)"
        mark = ""
        if expect_file:
            want = expected.get(row["name"])
            if want != v:
                bad += 1
                mark = f"  UNEXPECTED (expected {want})"
        print(f"{row['name']:40s} {v:14s} {text}{mark}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
