#!/usr/bin/env bash
# Every benchmark timed against its limit (benchmarks/expm_limit.hpp: counters limit_us and
# ratio_to_limit, each the median of pairs timed together), over several rounds, each round
# one process pinned to one core (taskset -c CORE): per benchmark, the ratio's median and range
# over the rounds.  A slow spell of this shared machine falls on both halves of a pair; the
# rounds show what is left of it.
# Usage: benchmarks/limit_ratios.sh [GYRO_BENCHMARKS] [ROUNDS] [CORE] [FILTER]
set -euo pipefail
bin=${1:-build/benchmarks/gyro_benchmarks} rounds=${2:-5} core=${3:-0}
filter=${4:-'^(BM_expm_solve/|rec/|mc/sample|track/expm/)'}
[ -x "$bin" ] || { echo "limit_ratios: $bin is not an executable (build the benchmarks first)" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for r in $(seq 1 "$rounds"); do
  taskset -c "$core" "$bin" --benchmark_filter="$filter" --benchmark_format=json --benchmark_out="$out/$r.json" \
    >/dev/null 2>&1 || { echo "limit_ratios: round $r failed" >&2; exit 1; }
done
python3 - "$out" "$rounds" <<'PY'
import glob, json, statistics, sys
by = {}
for f in sorted(glob.glob(sys.argv[1] + "/*.json")):
    for b in json.load(open(f))["benchmarks"]:
        if "ratio_to_limit" in b and b.get("run_type") == "iteration":
            name = b["run_name"].split("/iterations:")[0]
            by.setdefault(name, []).append((b["ratio_to_limit"], b["real_time"], b["limit_us"], b["time_unit"]))
print("%-28s %10s %12s %12s  %s" % ("benchmark", "ratio", "solve", "limit (us)", "ratio range over %s rounds" % sys.argv[2]))
for name, rows in sorted(by.items()):
    ratios = [r[0] for r in rows]
    t = statistics.median(r[1] for r in rows)
    print("%-28s %10.3f %9.4g %s %12.4g  %.3f-%.3f" % (name, statistics.median(ratios), t, rows[0][3],
          statistics.median(r[2] for r in rows), min(ratios), max(ratios)))
PY
