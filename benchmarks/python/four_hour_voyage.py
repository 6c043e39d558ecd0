"""A 4-hour voyage's case file, for work long enough to interrupt: 14 400 RMC sentences at 1 Hz
(speed 12 +- 2 kn, course 45 +- 20 deg, at 60 N) and a case file of Roitenberg's vertical on them.
python.signals and scripts/campaign_python.py send SIGINT into its verify() (about 5 s)."""
import math
import os


def _sentence(body):
    x = 0
    for ch in body:
        x ^= ord(ch)
    return "$%s*%02X\n" % (body, x)


def write_four_hour_case(folder):
    """Writes 4h.nmea and 4h.toml into `folder`; returns the case file's path."""
    with open(os.path.join(folder, "4h.nmea"), "w") as f:
        for s in range(14400):
            v = 12 + 2 * math.sin(2 * math.pi * s / 1800)
            c = (45 + 20 * math.sin(2 * math.pi * s / 600)) % 360
            t = "%02d%02d%02d" % (s // 3600, s // 60 % 60, s % 60)
            f.write(_sentence("GNRMC,%s,A,6000.000,N,00500.000,E,%.3f,%.2f,181226,,,A" % (t, v, c)))
    path = os.path.join(folder, "4h.toml")
    with open(path, "w") as f:
        f.write("\n".join(['id = "long"', "[instrument]", "s = 0.01", "k = 0.02", "r = 0.02", "[earth]",
                           "latitude_deg = 60", "[manoeuvre]", 'track = "4h.nmea"', "[initial]", "settled = true",
                           "[output]", "t_end_s = 14399", "intervals = 480", ""]))
    return path
