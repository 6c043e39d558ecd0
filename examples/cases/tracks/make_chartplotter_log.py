#!/usr/bin/env python3
"""Four hours of a coastal passage as a chartplotter logs it: samples every 2 or 3 s, speed and
course over ground with the receiver's noise, three stops where the course over ground is noise.

The motion (t in s from the log's start): moored until 900; away at up to 0.05 m/s^2 to 6 m/s
on a course of 75 deg; legs between waypoints, each course change at up to 0.5 deg/s and speed
changes between 4.5 and 7 m/s; a 15-minute stop from 5400 (a pilot boarding), a 10-minute stop
from 10800 (waiting for a bridge), and alongside from 14100 to the end at 14400.  Speed ramps are
cosine ramps (continuous acceleration, zero at both ends), 120 s long.

What the log adds, as receivers do: the interval between samples is 2 or 3 s at random (a
chartplotter's log rate is set in seconds and its clock is not the receiver's); SOG has Gaussian
noise of 0.02 m/s under way; at rest the receiver drifts, so its SOG is the size of a Gaussian
horizontal velocity of 0.04 m/s per axis (a Rayleigh variate, mean 0.05 m/s) and its COG is
uniform over the circle; under way COG has 0.3 deg of noise.  SOG is written with 3 decimals
(m/s), COG with 1 (deg), as most receivers print it.  The noise is seeded (random.Random(1943)),
so the file is reproducible; Python's random() is stable across versions (its documentation's
reproducibility note).

The case built on it (../chartplotter-4h.toml) holds the course below 0.2 m/s (the default), so
the drifting courses at rest do not turn the vertical; its pieces are the log's 2-3 s samples,
which cap an adaptive solver's steps (the case the tolerance rule's "work set by the pieces"
branch is for).

Run from this folder: python3 make_chartplotter_log.py   (writes chartplotter-4h.csv).
"""
import math
import random

SPAN = 14400.0                      # s
STOPS = [(5400.0, 6300.0), (10800.0, 11400.0), (14100.0, SPAN + 1e9)]
MOORED_UNTIL, RAMP = 900.0, 120.0   # s
# Legs: (time the course change starts, new course deg, new speed m/s).
LEGS = [(0.0, 75.0, 6.0), (2100.0, 110.0, 6.0), (3300.0, 60.0, 7.0), (4500.0, 95.0, 5.5),
        (6900.0, 140.0, 6.5), (8400.0, 100.0, 4.5), (9600.0, 185.0, 6.0), (12000.0, 150.0, 7.0),
        (13200.0, 200.0, 5.0)]
TURN_RATE = 0.5                     # deg/s


def ramp(t, t0, a, b):
    """a before t0, b after t0 + RAMP, a cosine ramp between."""
    if t <= t0:
        return a
    if t >= t0 + RAMP:
        return b
    return a + (b - a) * 0.5 * (1 - math.cos(math.pi * (t - t0) / RAMP))


def leg_speed(t):
    v = LEGS[0][2]
    for t0, _, speed in LEGS[1:]:
        v = ramp(t, t0, v, speed)
    return v


def speed(t):
    """The true speed: the legs' speeds, times 0 at the berth and at the stops."""
    factor = ramp(t, MOORED_UNTIL, 0.0, 1.0)
    for start, end in STOPS:
        if start - RAMP <= t <= end + RAMP:
            factor = min(factor, 1.0 - ramp(t, start - RAMP, 0.0, 1.0) + ramp(t, end, 0.0, 1.0))
    return leg_speed(t) * max(0.0, min(1.0, factor))


def course(t):
    """The true course: each leg's new course reached at TURN_RATE, the shorter way round."""
    c = LEGS[0][1]
    for t0, new, _ in LEGS[1:]:
        if t <= t0:
            break
        turn = (new - c + 180.0) % 360.0 - 180.0
        c += math.copysign(min(abs(turn), TURN_RATE * (t - t0)), turn)
    return c % 360.0


def main():
    rnd = random.Random(1943)
    gauss = lambda sigma: sigma * math.sqrt(-2 * math.log(1 - rnd.random())) * math.cos(2 * math.pi * rnd.random())
    rows = ["# four hours of a coastal passage (make_chartplotter_log.py): samples every 2-3 s, stops with drift",
            "t_s,speed,course_deg"]
    t = 0.0
    while t <= SPAN:
        v = speed(t)
        if v < 0.01:
            vn, ve = gauss(0.04), gauss(0.04)
            sog, cog = math.hypot(vn, ve), 360.0 * rnd.random()
        else:
            sog, cog = max(0.0, v + gauss(0.02)), (course(t) + gauss(0.3)) % 360.0
        rows.append("%.0f,%.3f,%.1f" % (t, sog, cog % 360.0))
        t += 2.0 if rnd.random() < 0.5 else 3.0
    with open("chartplotter-4h.csv", "w") as f:
        f.write("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
