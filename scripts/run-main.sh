#!/usr/bin/env bash
# The main job: build; run every case through every solver and every claim, printing the
# verification table; time the work–precision ladders (Google Benchmark, the wp/ benchmarks,
# 3 repetitions each); write the report to reports/ from the stored results of that one
# verification (verify --json, then report --from: nothing is solved twice; the report is kept
# intact if anything fails); with it, two design sweeps (sweep case): the zig-zag example on its
# recorded track, and random-turns.toml's vertical on 64 manoeuvres drawn from its [random_manoeuvre].
# With them, the rules' battery (gyro_battery table: honest and wrong integrators through the rules),
# and, where the Python module and SciPy are built and installed, SciPy's solve_ivp methods under
# the same rules and timed beside gyrobench's solvers (benchmarks/python/score_scipy.py, ~2 min).
# Exits 1 if a verification check failed or the battery found a wrong verdict (the report is
# written all the same).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build_dir=${BUILD_DIR:-build}
rc=0
"$build_dir"/gyrobench verify --json "$build_dir"/verify.json || rc=$?
[ "$rc" -le 1 ] || exit "$rc"
# The rules' battery (docs/verification-rules.md): honest and wrong integrators through the rules.
echo "main: the rules' battery, on every built-in case and every example case file (~4 min) ..." >&2
brc=0
case_files=()
for f in examples/cases/*.toml; do case_files+=(--case-file "$f"); done
"$build_dir"/battery/gyro_battery table --json "$build_dir"/battery.json --case '*' "${case_files[@]}" \
  > "$build_dir"/battery.txt || brc=$?
[ "$brc" -le 1 ] || exit "$brc"
[ "$brc" -eq 0 ] || rc=1
scores=()
if [ -x "$build_dir"/gyrobench-python ] && "$build_dir"/gyrobench-python -c "import gyrobench, scipy" 2>/dev/null; then
  echo "main: SciPy's solve_ivp methods under the rules, and their work beside gyrobench's (~2 min) ..." >&2
  "$build_dir"/gyrobench-python benchmarks/python/score_scipy.py --out "$build_dir"/scores.json
  scores=(--scores "$build_dir"/scores.json)
else
  echo "main: no Python module with SciPy in this build: the report has no SciPy section" >&2
fi
echo "main: timing the work-precision ladders, expm and the sweep against their limits (~3 min) ..." >&2
"$build_dir"/benchmarks/gyro_benchmarks --benchmark_filter='^(wp/|rec/|BM_expm_solve/|mc/sample|track/expm/|sweep/)' \
  --benchmark_repetitions=3 \
  --benchmark_min_time=0.01 --benchmark_report_aggregates_only=true --benchmark_format=console \
  --benchmark_out="$build_dir"/work_precision.json > "$build_dir"/work_precision.txt
# The design sweeps over the vertical's damping and free period (16 x 16 points, ~10 s and ~3 s), each
# in a folder of its own made for it.
echo "main: the design sweeps of the zig-zag and random-turns examples ..." >&2
design=$(mktemp -d "$build_dir"/design.XXXXXX)
trap 'rm -rf "$design"' EXIT
"$build_dir"/gyrobench sweep case --case-file examples/cases/zigzag-20-20.toml --vary s=0.002:0.04:16 \
  --vary free_period_min=2:12:16 --out "$design"/zigzag > "$build_dir"/zigzag-design.txt
"$build_dir"/gyrobench sweep case --case-file examples/cases/random-turns.toml --vary s=0.002:0.04:16 \
  --vary free_period_min=2:12:16 --samples 64 --out "$design"/random-turns > "$build_dir"/random-turns-design.txt
"$build_dir"/gyrobench report --from "$build_dir"/verify.json --out reports --bench "$build_dir"/work_precision.json \
  --sweep "$design"/zigzag/summary.json --sweep "$design"/random-turns/summary.json \
  --battery "$build_dir"/battery.json "${scores[@]}"
exit "$rc"
