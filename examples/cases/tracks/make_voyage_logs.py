#!/usr/bin/env python3
"""One voyage, written as the instruments of the field record it: a chartplotter's NMEA 0183 log,
a handheld's GPX, a spreadsheet export in knots with its own column names, and gyrobench's own
CSV.  The four describe the same motion, so a case on each gives the same deviations (the
tolerance is derived in tests/tracks/test_voyage_formats.cpp).

The voyage (times from 2026-12-18T23:48:00Z, across midnight): 300 s straight at 6 m/s on a
course of 30 deg, a turn to 90 deg at up to 0.5 deg/s, a smooth stop (cosine ramp over 100 s),
five minutes at rest on the same course, the same ramp back to 5 m/s, and an S-turn between 90
and 130 deg until 1800 s.  Positions on WGS84 are integrated from the velocity with
GeographicLib's direct geodesic problem (Debian python3-geographiclib) in 0.05 s steps at the
step's midpoint velocity, so the GPX's positions are the motion's to 1e-9 deg, far below the
tolerance the test derives.  The logs sample it at 1 Hz.

The NMEA log is written as a chartplotter writes it, with what such logs hold: every second a
GNRMC, a GPGGA and an IIVTG (talkers GN, GP, II), a GPGSV now and then (skipped: satellites), an
empty heading sentence ($IIHDT,,T*0C: dropped), a GPZDA every 30 s, GPGLL around midnight, an
empty COG at rest (a receiver has no course when still), times with and without fractions, one
sentence with a bad checksum (dropped: that second has no sample) and one RMC whose
checksum is 00 (valid).  SOG in knots with 3 decimals, COG with 2 (more than the 1 of most
receivers: the test's tolerance follows from the digits written).

Run from this folder: python3 make_voyage_logs.py   (writes voyage.nmea, voyage.gpx, voyage.csv,
voyage-kn.csv).
"""
import math
from datetime import datetime, timedelta, timezone

from geographiclib.geodesic import Geodesic

START = datetime(2026, 12, 18, 23, 48, 0, tzinfo=timezone.utc)
LAT0, LON0 = 60.0, 5.0        # deg: off Bergen
SPAN, DT = 1800, 0.05         # s
KNOT = 1852.0 / 3600.0        # m/s


def ramp(t, t0, t1, a, b):
    """a before t0, b after t1, a cosine ramp between (continuous rate, zero at both ends)."""
    if t <= t0:
        return a
    if t >= t1:
        return b
    return a + (b - a) * 0.5 * (1 - math.cos(math.pi * (t - t0) / (t1 - t0)))


def speed(t):
    if t < 600:
        return 6.0
    if t < 700:
        return ramp(t, 600, 700, 6.0, 0.0)
    if t < 1000:
        return 0.0
    return ramp(t, 1000, 1100, 0.0, 5.0)


def course(t):
    """deg, clockwise from north: 30, turned to 90 (300-420 s), then an S-turn from 1200 s."""
    c = ramp(t, 300, 420, 30.0, 90.0)
    if t > 1200:
        c += 20.0 * (1 - math.cos(2 * math.pi * (t - 1200) / 300.0))
    return c


def positions():
    """(lat, lon) every second, integrated from the velocity on WGS84."""
    g = Geodesic.WGS84
    lat, lon, out = LAT0, LON0, [(LAT0, LON0)]
    steps_per_s = round(1 / DT)
    for i in range(SPAN * steps_per_s):
        tm = (i + 0.5) * DT
        v = speed(tm)
        if v > 0:
            r = g.Direct(lat, lon, course(tm), v * DT)
            lat, lon = r["lat2"], r["lon2"]
        if (i + 1) % steps_per_s == 0:
            out.append((lat, lon))
    return out


def checksum(body):
    x = 0
    for ch in body:
        x ^= ord(ch)
    return x


def sentence(body):
    return "$%s*%02X" % (body, checksum(body))


def nmea_lat(lat):
    d = int(abs(lat))
    return "%02d%08.5f,%s" % (d, (abs(lat) - d) * 60, "N" if lat >= 0 else "S")


def nmea_lon(lon):
    d = int(abs(lon))
    return "%03d%08.5f,%s" % (d, (abs(lon) - d) * 60, "E" if lon >= 0 else "W")


def rmc_with_checksum_00(hms, lat, lon, sog, cog, date):
    """An RMC whose XOR is 0: the magnetic variation (not read) chosen to make it so."""
    for var in range(0, 1000):
        for hemi in "EW":
            body = "GNRMC,%s,A,%s,%s,%.3f,%.2f,%s,%d.%d,%s,A" % (hms, lat, lon, sog, cog, date, var // 10,
                                                                  var % 10, hemi)
            if checksum(body) == 0:
                return "$%s*00" % body
    raise RuntimeError("no magnetic variation gives checksum 00")


def main():
    pos = positions()
    nmea, gpx_pts, csv, csv_kn = [], [], [], []
    for t in range(SPAN + 1):
        when = START + timedelta(seconds=t)
        lat, lon = pos[t]
        v, c = speed(t), course(t) % 360.0
        sog, cog = v / KNOT, c
        # Seconds with fractions for the first ten minutes, without after (receivers differ).
        hms = when.strftime("%H%M%S") + (".00" if t < 600 else "")
        date = when.strftime("%d%m%y")
        cog_text = "" if v == 0 else "%.2f" % cog  # at rest a receiver gives no course
        if t == 250:
            nmea.append(rmc_with_checksum_00(hms, nmea_lat(lat), nmea_lon(lon), sog, cog, date))
        else:
            body = "GNRMC,%s,A,%s,%s,%.3f,%s,%s,,,A" % (hms, nmea_lat(lat), nmea_lon(lon), sog, cog_text, date)
            line = sentence(body)
            if t == 1300:  # corrupted on the wire: the checksum no longer matches
                line = line[:-1] + ("0" if line[-1] != "0" else "1")
            nmea.append(line)
        nmea.append(sentence("GPGGA,%s,%s,%s,1,09,0.9,3.0,M,39.0,M,," % (hms, nmea_lat(lat), nmea_lon(lon))))
        if t != 1300:  # the VTG repeats the RMC's velocity; at 1300 s nothing restores it
            nmea.append(sentence("IIVTG,%s,T,,M,%.3f,N,%.3f,K,A" % (cog_text, sog, sog * KNOT * 3.6)))
        if t % 30 == 0:
            nmea.append(sentence("GPZDA,%s,%s,%s,%s,00,00" % (hms, when.strftime("%d"), when.strftime("%m"),
                                                               when.strftime("%Y"))))
        if t % 7 == 0:
            nmea.append(sentence("GPGSV,3,1,09,05,45,120,40,12,30,300,38,15,60,045,42,24,10,200,30"))
        if t % 11 == 0:
            nmea.append("$IIHDT,,T*0C")
        if 700 <= t <= 730:  # midnight at t = 720 s: the GLL's time-only sentences around it
            nmea.append(sentence("GPGLL,%s,%s,%s,A,A" % (nmea_lat(lat), nmea_lon(lon), hms)))
        gpx_pts.append('      <trkpt lat="%.9f" lon="%.9f"><time>%s</time></trkpt>' %
                       (lat, lon, when.strftime("%Y-%m-%dT%H:%M:%SZ")))
        csv.append("%d,%.6f,%.6f" % (t, v, c))
        csv_kn.append('%s;%.7f;"%.4f";%.3f' % (when.strftime("%Y-%m-%dT%H:%M:%SZ"), lat, sog, cog))
    with open("voyage.nmea", "w") as f:
        f.write("\n".join(nmea) + "\n")
    with open("voyage.gpx", "w") as f:
        f.write('<?xml version="1.0" encoding="UTF-8"?>\n'
                '<gpx version="1.1" creator="make_voyage_logs.py" xmlns="http://www.topografix.com/GPX/1/1">\n'
                '  <trk>\n    <name>voyage</name>\n    <trkseg>\n' + "\n".join(gpx_pts) +
                "\n    </trkseg>\n  </trk>\n</gpx>\n")
    with open("voyage.csv", "w") as f:
        f.write("# one voyage (make_voyage_logs.py): t = 0 at 2026-12-18T23:48:00Z\nt_s,speed,course_deg\n" +
                "\n".join(csv) + "\n")
    with open("voyage-kn.csv", "w") as f:
        f.write("Time (UTC);Latitude;SOG (kn);COG (deg T)\n" + "\n".join(csv_kn) + "\n")


if __name__ == "__main__":
    main()
