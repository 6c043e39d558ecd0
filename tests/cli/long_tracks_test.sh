#!/usr/bin/env bash
# Long recorded tracks verify: a 4-hour NMEA log at 1 Hz (14 400 samples) judges every solver —
# the fixed-step ladders keep the rungs that fit the step budget and name the ones they skip —
# and a 10^6-sample track's fixed-step rows say that no rung fits, instead of stopping verify.
# Usage: long_tracks_test.sh path/to/gyrobench
set -u
bin=$1
fail=0
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
python3 - "$d" <<'PY'
import math, sys
d = sys.argv[1]
def nmea(body):
    x = 0
    for ch in body:
        x ^= ord(ch)
    return "$%s*%02X\n" % (body, x)
with open(d + "/4h.nmea", "w") as f:
    for s in range(14400):
        v = 12 + 2 * math.sin(2 * math.pi * s / 1800)
        c = (45 + 20 * math.sin(2 * math.pi * s / 600)) % 360
        t = "%02d%02d%02d" % (s // 3600, s // 60 % 60, s % 60)
        f.write(nmea("GNRMC,%s,A,6000.000,N,00500.000,E,%.3f,%.2f,181226,,,A" % (t, v, c)))
with open(d + "/1e6.csv", "w") as f:
    f.write("t_s,speed,course_deg\n")
    f.writelines("%d,%.6f,%.4f\n" % (s, 8 + math.sin(2 * math.pi * s / 1800), 45 + 20 * math.sin(2 * math.pi * s / 600))
                 for s in range(1000001))
PY
case_file() {  # case_file FILE TRACK T_END
  printf '%s\n' 'id = "long"' '[instrument]' 's = 0.01' 'k = 0.02' 'r = 0.02' '[earth]' 'latitude_deg = 60' \
    '[manoeuvre]' "track = \"$2\"" '[initial]' 'settled = true' '[output]' "t_end_s = $3" 'intervals = 480' >"$1"
}
case_file "$d/4h.toml" 4h.nmea 14399
out=$("$bin" verify --case-file "$d/4h.toml" 2>&1); rc=$?
[ $rc = 0 ] || { echo "FAIL: verify on the 4-hour log exited $rc: $(tail -1 <<<"$out")"; fail=1; }
for s in $("$bin" list --json | python3 -c 'import json,sys; print(" ".join(s["id"] for s in json.load(sys.stdin)["solvers"]))'); do
  grep -q "^long  *$s " <<<"$out" || { echo "FAIL: the 4-hour log has no verdict for $s"; fail=1; }
done
grep "^long  *rk4 *order" <<<"$out" | grep -q "not run, over the step budget of 1.14e+06 steps: dt = 0.0125 s" ||
  { echo "FAIL: rk4's order row does not name the rungs it skipped: $(grep '^long  *rk4' <<<"$out")"; fail=1; }
case_file "$d/1e6.toml" 1e6.csv 1000000
out=$("$bin" verify --case-file "$d/1e6.toml" --solver 'rk4' 2>&1); rc=$?
[ $rc = 0 ] || { echo "FAIL: verify --solver rk4 on 10^6 samples exited $rc: $(tail -1 <<<"$out")"; fail=1; }
grep "^long  *rk4 *order *not applicable" <<<"$out" | grep -q "no rung of the ladder fits the step budget" ||
  { echo "FAIL: rk4 on 10^6 samples: $(grep '^long' <<<"$out")"; fail=1; }
[ $fail = 0 ] && echo "long tracks: every solver judged on a 4-hour log; the 10^6-sample track's ladder says what does not fit"
exit $fail
