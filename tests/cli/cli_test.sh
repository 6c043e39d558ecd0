#!/usr/bin/env bash
# The command line's contract: exit codes and one-line messages for bad input, and the JSON
# field names that other tools read.  Usage: cli_test.sh path/to/gyrobench [SECTION]: with
# SECTION (usage, run-json, ballistic, sweeps, report-refusals, report, case-file, study, design, track), that one alone (ctest
# runs each as its own test, cli.SECTION).
set -u
bin=$1
only=${2:-}
fail=0
ran=0
want() { if [ -z "$only" ] || [ "$only" = "$1" ]; then ran=1; return 0; fi; return 1; }
expect() {  # expect CODE PATTERN -- args...
  local code=$1 pattern=$2; shift 3
  local out err rc
  err=$("$bin" "$@" 2>&1 >/dev/null); rc=$?
  if [ "$rc" != "$code" ]; then echo "FAIL: gyrobench $* exited $rc, expected $code ($err)"; fail=1; return; fi
  if [ -n "$pattern" ] && ! grep -q -- "$pattern" <<<"$err"; then echo "FAIL: gyrobench $*: stderr '$err' lacks '$pattern'"; fail=1; fi
  if [ "$code" = 2 ] && [ "$(printf '%s\n' "$err" | wc -l)" != 1 ]; then echo "FAIL: gyrobench $*: message is not one line: $err"; fail=1; fi
}
if want usage; then
expect 0 "" -- --help
expect 0 "" -- list
expect 0 "" -- --version
# The version's lines: the project's version (CMake's), the commit, the build, each optional part.
v=$("$bin" --version)
src=$(cd "$(dirname "$0")/../.." && pwd)
cmake_v=$(sed -n 's/^project(gyrobench VERSION \([0-9.]*\) .*/\1/p' "$src/CMakeLists.txt")
[ "$(head -1 <<<"$v")" = "gyrobench $cmake_v" ] || { echo "FAIL: --version's first line is '$(head -1 <<<"$v")', not 'gyrobench $cmake_v'"; fail=1; }
for k in "commit: " "build type: " "CVODE: " "MPI: " "Python module: "; do
  grep -q "^$k" <<<"$v" || { echo "FAIL: --version has no line '$k...'"; fail=1; }
done
"$bin" --help | grep -q -- "--version" || { echo "FAIL: --help does not list --version"; fail=1; }
expect 0 "" -- run --help
expect 0 "" -- verify --help
expect 2 "unknown command" -- frobnicate
expect 2 "unknown case" -- run nope --solver rk4
expect 2 "unknown solver" -- run r3-fixed-base --solver euler
expect 2 "no parameter 'kk'" -- run r3-fixed-base --solver rk4 --set kk=1
expect 2 "not a finite number" -- run r3-fixed-base --solver rk4 --set k=abc
expect 2 "non-physical" -- run r3-fixed-base --solver rk4 --set k=-0.02
expect 2 "rtol" -- run r3-fixed-base --solver dopri5 --rtol 0
expect 2 "rtol" -- run r3-fixed-base --solver dopri5 --rtol 5
expect 2 "dt" -- run r3-fixed-base --solver rk4 --dt -1
expect 2 "resonant" -- run r5-circulation --solver expm --set s=0 --set omega=0.02
expect 2 "no case matches" -- verify --case 'zz*'
fi
if want run-json; then
json=$("$bin" run r3-fixed-base --solver expm --json)
for key in '"case"' '"solver"' '"state_names"' '"times"' '"states"' '"reference"' '"errors"' '"counters"'; do
  grep -q -- "$key" <<<"$json" || { echo "FAIL: run --json lacks $key"; fail=1; }
done
grep -qi nan <<<"$json" && { echo "FAIL: NaN in JSON"; fail=1; }
"$bin" run r3-fixed-base --solver rk4 --csv | head -1 | grep -q '^t,alpha,beta,gamma,delta,ref_alpha' || { echo "FAIL: csv header"; fail=1; }
fi
if want ballistic; then
expect 0 "" -- ballistic --s-nu 1.73 --kr-nu2 2
expect 0 "" -- ballistic --tau-s-min 48.7333 --minimize-b --json
expect 0 "" -- ballistic --s-nu 2 --kr-nu2 1
expect 2 "aperiodic" -- ballistic --s-nu 3 --kr-nu2 1
expect 2 "required" -- ballistic --s-nu 1.73
expect 2 "not a finite number" -- ballistic --s-nu x --kr-nu2 2
expect 2 "must be > 0" -- ballistic --s-nu 1 --kr-nu2 -2
bj=$("$bin" ballistic --s-nu 1.73 --kr-nu2 2 --json)
for key in q_nu lambda tg_lambda sin_eps eps D one_over_1_minus_D f1 f2 B C1 C0 Wm_rad Wm_arcmin t1_s; do
  grep -q "\"$key\"" <<<"$bj" || { echo "FAIL: ballistic --json lacks $key"; fail=1; }
done
# B at the paper's instrument, from the formulas (7.38): 1.1312 (Table 1 prints 1.12)
grep -q '"B": 1.1311' <<<"$bj" || { echo "FAIL: ballistic B at s = 1.73, kr = 2: $(grep '"B"' <<<"$bj")"; fail=1; }
fi
if want sweeps; then
# Sweeps: the summary is the same bytes for any thread count, and so is the set of sample lines
# in the shards (written in the order blocks finish: compared sorted).
sd=$(mktemp -d)
"$bin" sweep ballistic-grid --points 100 --threads 1 --json "$sd/g1.json" >/dev/null &&
"$bin" sweep ballistic-grid --points 100 --threads 2 --json "$sd/g2.json" >/dev/null ||
  { echo "FAIL: sweep ballistic-grid failed"; fail=1; }
cmp -s "$sd/g1.json" "$sd/g2.json" || { echo "FAIL: ballistic-grid depends on --threads"; fail=1; }
"$bin" sweep monte-carlo --case r6-schuler --samples 40 --threads 1 --out "$sd/m1" >/dev/null 2>&1 &&
"$bin" sweep monte-carlo --case r6-schuler --samples 40 --threads 2 --block 3 --out "$sd/m2" >/dev/null 2>&1 ||
  { echo "FAIL: sweep monte-carlo failed"; fail=1; }
cmp -s "$sd/m1/summary.json" "$sd/m2/summary.json" || { echo "FAIL: monte-carlo depends on --threads or --block"; fail=1; }
cmp -s <(sort "$sd"/m1/samples-*.jsonl) <(sort "$sd"/m2/samples-*.jsonl) ||
  { echo "FAIL: monte-carlo's samples depend on --threads or --block"; fail=1; }
[ "$(cat "$sd"/m1/samples-*.jsonl | wc -l)" = 40 ] || { echo "FAIL: monte-carlo --out: not 40 sample lines"; fail=1; }
# Resume after a kill: a sweep killed (SIGKILL) after some blocks, resumed, gives the summary and
# the samples of an uninterrupted run.
"$bin" sweep monte-carlo --case r6-schuler --samples 20000 --threads 1 --block 100 --out "$sd/k" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 400); do
  [ "$(cat "$sd"/k/blocks-*.jsonl 2>/dev/null | wc -l)" -ge 10 ] && break
  sleep 0.05
done
kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
done_before=$(cat "$sd"/k/blocks-*.jsonl | wc -l)
printf '{"index": 99' >>"$sd/k/samples-00000.jsonl"  # a torn line, as a kill mid-write leaves
[ -e "$sd/k/summary.json" ] && { echo "FAIL: resume test: the sweep finished before the kill (no kill tested)"; fail=1; }
expect 2 "holds a sweep already" -- sweep monte-carlo --case r6-schuler --samples 20000 --threads 1 --block 100 --out "$sd/k"
expect 2 "holds another sweep" -- sweep monte-carlo --case r6-schuler --samples 20001 --threads 1 --block 100 --out "$sd/k" --resume
"$bin" sweep monte-carlo --case r6-schuler --samples 20000 --threads 2 --block 100 --out "$sd/k" --resume >"$sd/k.err" 2>&1 ||
  { echo "FAIL: sweep --resume failed: $(cat "$sd/k.err")"; fail=1; }
grep -q "blocks done before, resumed" "$sd/k.err" || { echo "FAIL: --resume did not resume: $(cat "$sd/k.err")"; fail=1; }
"$bin" sweep monte-carlo --case r6-schuler --samples 20000 --threads 2 --block 100 --out "$sd/k0" >/dev/null 2>&1
cmp -s "$sd/k/summary.json" "$sd/k0/summary.json" || { echo "FAIL: the resumed sweep's summary differs"; fail=1; }
cmp -s <(sort "$sd"/k/samples-*.jsonl) <(sort "$sd"/k0/samples-*.jsonl) ||
  { echo "FAIL: the resumed sweep's samples differ (lost, torn or repeated lines)"; fail=1; }
echo "sweeps: resumed after a kill at $done_before of 200 blocks"
mkdir "$sd/foreign" && echo keep >"$sd/foreign/notes.txt"
expect 2 "not empty and not a gyrobench sweep folder" -- sweep monte-carlo --case r6-schuler --samples 4 --out "$sd/foreign"
[ "$(cat "$sd/foreign/notes.txt")" = keep ] && [ "$(ls "$sd/foreign")" = notes.txt ] || { echo "FAIL: a foreign folder was touched"; fail=1; }
expect 2 "--resume needs --out" -- sweep monte-carlo --case r6-schuler --samples 4 --resume
rm -rf "$sd"
expect 2 "no 'seed'" -- sweep monte-carlo --case r3-fixed-base --samples 4
expect 2 "which one? ballistic-grid or monte-carlo or case ('nope' is not one)" -- sweep nope
expect 2 "--threads" -- sweep ballistic-grid --threads 0
fi
if want report-refusals; then
expect 2 "is not a folder" -- report --out /nonexistent-dir/report
expect 2 "report: --out is required" -- report
# A bad benchmark file is bad input: it stops the report before any work, one line, exit 2,
# nothing written.
bd=$(mktemp -d)
expect 2 "none.json: cannot be read" -- report --out "$bd/rep" --bench "$bd/none.json"
echo '{"benchmarks": [' > "$bd/bad.json"
expect 2 "is not JSON: parse error at line 2, column 1: syntax error while parsing value - unexpected end of input" -- report --out "$bd/rep" --bench "$bd/bad.json"
echo '{"context": {}, "benchmarks": []}' > "$bd/empty.json"
expect 2 "holds no wp/ benchmark" -- report --out "$bd/rep" --bench "$bd/empty.json"
[ -e "$bd/rep" ] && { echo "FAIL: report wrote a folder despite a bad --bench file"; fail=1; }
# A bad battery file likewise: another schema, or a row with an expectation the battery never writes.
echo '{"schema": "gyrobench.verify", "schema_version": 1, "checks": []}' > "$bd/battery.json"
expect 2 "report: --battery $bd/battery.json: schema 'gyrobench.verify', not 'gyrobench.battery'" -- report --out "$bd/rep" --battery "$bd/battery.json"
echo '{"schema": "gyrobench.battery", "schema_version": 1, "rows": [{"solver": "s", "role": "honest", "case": "c", "check": "order", "expected": "maybe", "got": "pass", "correct": true}]}' > "$bd/battery.json"
expect 2 "unknown expectation 'maybe'" -- report --out "$bd/rep" --battery "$bd/battery.json"
[ -e "$bd/rep" ] && { echo "FAIL: report wrote a folder despite a bad --battery file"; fail=1; }
rm -rf "$bd"
fi
if want report; then
# A report into a fresh folder: written whole, with its figures; a file of the user's put into
# it stops the next run (it is not the report's to delete); without it a second run replaces it.
tmpd=$(mktemp -d)
if "$bin" report --out "$tmpd/rep" 2>/dev/null && [ -f "$tmpd/rep/index.html" ] && [ -n "$(ls "$tmpd/rep/figures"/*.png 2>/dev/null)" ]; then
  echo stale > "$tmpd/rep/stale-file"
  # The second run with a (tiny, hand-written) benchmark file in Google Benchmark's format.
  cat > "$tmpd/bench.json" <<'JSON'
{"context": {"date": "2026-12-14", "num_cpus": 2},
 "benchmarks": [
  {"name": "wp/r3-fixed-base/expm/exact_median", "run_name": "wp/r3-fixed-base/expm/exact", "run_type": "aggregate",
   "aggregate_name": "median", "repetitions": 3, "cpu_time": 3.9, "time_unit": "us", "rel_error": 1.7e-15, "parameter": 0,
   "rhs_evals": 0, "jacobian_evals": 0, "steps_accepted": 0, "steps_rejected": 0, "matrix_exponentials": 1},
  {"name": "wp/r3-fixed-base/expm/exact_cv", "run_name": "wp/r3-fixed-base/expm/exact", "run_type": "aggregate",
   "aggregate_name": "cv", "repetitions": 3, "cpu_time": 0.02, "time_unit": "us", "rel_error": 0, "rhs_evals": NaN},
  {"name": "wp/r3-fixed-base/cvode_adams/rtol=1e-07", "run_name": "wp/r3-fixed-base/cvode_adams/rtol=1e-07",
   "run_type": "iteration", "repetitions": 1, "cpu_time": 361000, "time_unit": "ns", "rel_error": 6.6e-7, "parameter": 1e-7,
   "rhs_evals": 240, "jacobian_evals": 0, "steps_accepted": 60, "steps_rejected": 2, "matrix_exponentials": 0},
  {"name": "BM_phi_loop/240", "run_type": "iteration", "cpu_time": 1.6, "time_unit": "us"}
 ]}
JSON
  expect 2 "holds stale-file, which the report there did not write" -- report --out "$tmpd/rep" --bench "$tmpd/bench.json"
  [ "$(cat "$tmpd/rep/stale-file")" = stale ] || { echo "FAIL: report touched a file of the user's"; fail=1; }
  rm "$tmpd/rep/stale-file"
  old_inode=$(stat -c %i "$tmpd/rep/index.md")
  "$bin" report --out "$tmpd/rep" --bench "$tmpd/bench.json" 2>/dev/null
  [ "$(stat -c %i "$tmpd/rep/index.md")" != "$old_inode" ] || { echo "FAIL: report did not replace the old folder"; fail=1; }
  # A report with its benchmark files is replaced by the next one (benchmarks.json is ours).
  "$bin" report --out "$tmpd/rep" --bench "$tmpd/bench.json" 2>/dev/null ||
    { echo "FAIL: report did not replace a report holding its own benchmarks.json"; fail=1; }
  grep -q "r3-fixed-base,1e-06,cvode_adams,rtol=1e-07,6.600e-07,361," "$tmpd/rep/time_to_accuracy.csv" ||
    { echo "FAIL: report --bench: time_to_accuracy.csv lacks the ns-to-us converted CVODE row"; fail=1; }
  grep -q "| r3-fixed-base | 1e-06 | expm (exact) 3.9 µs | not reached | cvode_adams (rtol=1e-07) 361 µs | 92.6 | — |" "$tmpd/rep/index.md" ||
    { echo "FAIL: report --bench: no CVODE comparison row in index.md"; fail=1; }
  rm -f "$tmpd/bench.json"
  [ -n "$(ls -A "$tmpd" | grep -v '^rep$')" ] && { echo "FAIL: report left temporary folders: $(ls -A "$tmpd")"; fail=1; }
else
  echo "FAIL: report --out $tmpd/rep did not write a report"; fail=1
fi
rm -rf "$tmpd"
fi
if want case-file; then
# A user's own case from a file: run and verify through the same commands, the file's errors
# one line and exit 2, and a case file beside a CASE refused.
ex=$(dirname "$0")/../../examples/cases
expect 0 "" -- run --case-file "$ex/r5-circulation.toml" --solver dopri5
cj=$("$bin" run --case-file "$ex/r5-circulation.toml" --solver rk4 --json)
grep -q '"case": "r5-circulation-file"' <<<"$cj" || { echo "FAIL: run --case-file --json lacks the file's case id"; fail=1; }
"$bin" verify --case-file "$ex/r4-rolling.toml" --solver 'rk4' >/dev/null || { echo "FAIL: verify --case-file r4-rolling.toml failed"; fail=1; }
cf=$(mktemp -d)
printf '[instrument]\ns = 0.01\nk = 0.02\nr = 0.02\n[manoeuvre]\nsped = 5\n[output]\nt_end_s = 10\n' > "$cf/typo.toml"
expect 2 "typo.toml:6:1: unknown key 'sped' in .manoeuvre. (did you mean 'speed'?)" -- verify --case-file "$cf/typo.toml"
expect 2 "cannot be read" -- run --case-file "$cf/none.toml" --solver dopri5
expect 2 "not both" -- run r3-fixed-base --case-file "$ex/r4-rolling.toml" --solver dopri5
expect 2 "which case?" -- run --solver dopri5
rm -rf "$cf"
fi
if want study; then
# gyrobench study: the folder written whole, its figures drawn, its summary in study.json; a bad
# case file or a folder that is not ours refused before any work, with nothing written.
ex=$(dirname "$0")/../../examples/cases
sd=$(mktemp -d)
if command -v gnuplot >/dev/null; then
  expect 0 "written to" -- study "$ex/zigzag-20-20.toml" --out "$sd/zz" --solver 'dopri5' --repetitions 1
  for f in index.md index.html study.json deviations.csv costs.csv cheapest.csv figures/zigzag-20-20-deviations.png \
           figures/zigzag-20-20-work-precision.png .gyrobench-report; do
    [ -s "$sd/zz/$f" ] || { echo "FAIL: study: $f missing or empty"; fail=1; }
  done
  grep -q '"schema": "gyrobench.study"' "$sd/zz/study.json" || { echo "FAIL: study.json lacks its schema"; fail=1; }
  grep -q '"W_m_inf_arcmin"' "$sd/zz/study.json" || { echo "FAIL: study.json lacks W_m_inf_arcmin"; fail=1; }
  # Again over its own folder: replaced (it is ours).
  expect 0 "written to" -- study "$ex/zigzag-20-20.toml" --out "$sd/zz" --solver 'expm' --repetitions 1
fi
mkdir "$sd/mine" && echo keep > "$sd/mine/notes.txt"
expect 2 "" -- study "$ex/zigzag-20-20.toml" --out "$sd/mine" --solver expm
[ "$(ls -A "$sd/mine")" = notes.txt ] || { echo "FAIL: study touched a folder that is not ours"; fail=1; }
printf '[instrument]\ns = 0.01\nk = 0.02\nr = 0.02\n[manoeuvre]\nspeed = 5\n[output]\nt_end = 10\n' > "$sd/bad.toml"
expect 2 "bad.toml:8:1: unknown key 't_end' in .output. (did you mean 't_end_s'?)" -- study "$sd/bad.toml" --out "$sd/new"
[ ! -e "$sd/new" ] || { echo "FAIL: study wrote a folder for a bad case file"; fail=1; }
expect 2 "no solver matches" -- study "$ex/zigzag-20-20.toml" --out "$sd/new" --solver 'nope*'
expect 2 "must be in (0, 1)" -- study "$ex/zigzag-20-20.toml" --out "$sd/new" --target 2
expect 2 "required" -- study --out "$sd/new"
rm -rf "$sd"
fi
if want design; then
# gyrobench sweep case: the design sweep over the zig-zag's instrument.  The grid point equal to
# the file's own instrument (s = 0.01, k = 0.02, r = 0.02: free period 2 pi / sqrt(kr) =
# 5.2359877559829887 min) gives study's numbers to the printed digits; the report folder holds
# the table and the heat map; bad axes and a value the file's rules refuse stop it before any
# work, with nothing written.
ex=$(dirname "$0")/../../examples/cases
sd=$(mktemp -d)
out=$("$bin" sweep case --case-file "$ex/zigzag-20-20.toml" --vary s=0.01:0.01:1 \
  --vary free_period_min=5.2359877559829887:5.2359877559829887:1 2>&1) || { echo "FAIL: sweep case: $out"; fail=1; }
grep -Eq "^0\.01 +5\.23599 +32\.1 +33\.11 +89\.47$" <<<"$out" ||
  { echo "FAIL: sweep case at the file's instrument is not study's 32.1' / 33.11' / 89.47': $out"; fail=1; }
if command -v gnuplot >/dev/null; then
  expect 0 "heat maps in" -- sweep case --case-file "$ex/zigzag-20-20.toml" --vary s=0.004:0.02:3 --vary k=0.01:0.03:3 --out "$sd/d"
  for f in summary.json sweep.json report/index.html report/grid.csv report/figures/zigzag-20-20-max_tilt_arcmin.png \
           report/figures/zigzag-20-20-max_W_over_W_m_inf.png; do
    [ -s "$sd/d/$f" ] || { echo "FAIL: sweep case: $f missing or empty"; fail=1; }
  done
  [ "$(tail -n +2 "$sd/d/report/grid.csv" | wc -l)" = 9 ] || { echo "FAIL: sweep case: grid.csv has not 9 points"; fail=1; }
  # The same sweep again with --resume: every point done, the same summary.
  cp "$sd/d/summary.json" "$sd/first.json"
  expect 0 "heat maps in" -- sweep case --case-file "$ex/zigzag-20-20.toml" --vary s=0.004:0.02:3 --vary k=0.01:0.03:3 --out "$sd/d" --resume
  cmp -s "$sd/first.json" "$sd/d/summary.json" || { echo "FAIL: sweep case --resume changed the summary"; fail=1; }
  # The main report shows a design sweep as its own section (report --sweep), from the summary.
  "$bin" verify --case r3-fixed-base --solver expm --json "$sd/v.json" >/dev/null 2>&1
  expect 0 "written to" -- report --from "$sd/v.json" --sweep "$sd/d/summary.json" --out "$sd/rep"
  for f in zigzag-20-20-design.json zigzag-20-20-design.csv figures/zigzag-20-20-max_tilt_arcmin.png; do
    [ -s "$sd/rep/$f" ] || { echo "FAIL: report --sweep: $f missing or empty"; fail=1; }
  done
  grep -q "Design sweep: zigzag-20-20" "$sd/rep/index.md" || { echo "FAIL: report --sweep: no section"; fail=1; }
  # Drawn manoeuvres (--samples M, the file's [random_manoeuvre]): the same bytes on 1 and 2
  # threads and any block; the report takes both sweeps, each its own section; one case twice
  # is refused.
  for t in 1 2; do
    "$bin" sweep case --case-file "$ex/random-turns.toml" --vary s=0.004:0.02:3 --vary free_period_min=3:9:2 \
      --samples 7 --threads $t --block $((t * 3)) --out "$sd/rt$t" >"$sd/rt$t.txt" 2>&1 ||
      { echo "FAIL: sweep case --samples (threads $t): $(cat "$sd/rt$t.txt")"; fail=1; }
  done
  cmp -s "$sd/rt1/summary.json" "$sd/rt2/summary.json" || { echo "FAIL: sweep case --samples: threads change the summary"; fail=1; }
  grep -q "6 grid points, 7 drawn manoeuvres each" "$sd/rt1.txt" || { echo "FAIL: sweep case --samples: $(cat "$sd/rt1.txt")"; fail=1; }
  [ "$(cat "$sd"/rt1/samples-*.jsonl | wc -l)" = 42 ] || { echo "FAIL: sweep case --samples: not 42 sample lines"; fail=1; }
  grep -q '"manoeuvre_draw"' "$sd/rt1/samples-00000.jsonl" || { echo "FAIL: sweep case --samples: no draw in the lines"; fail=1; }
  expect 2 "differs from this command's settings" -- sweep case --case-file "$ex/random-turns.toml" --vary s=0.004:0.02:3 \
    --vary free_period_min=3:9:2 --samples 8 --out "$sd/rt1" --resume
  expect 0 "written to" -- report --from "$sd/v.json" --sweep "$sd/d/summary.json" --sweep "$sd/rt1/summary.json" --out "$sd/rep"
  for f in zigzag-20-20-design.json random-turns-design.json random-turns-design.csv; do
    [ -s "$sd/rep/$f" ] || { echo "FAIL: report --sweep twice: $f missing or empty"; fail=1; }
  done
  grep -q "Design sweep: random-turns" "$sd/rep/index.md" || { echo "FAIL: report --sweep twice: no second section"; fail=1; }
  expect 2 "two design sweeps of case 'random-turns'" -- report --from "$sd/v.json" --sweep "$sd/rt1/summary.json" \
    --sweep "$sd/rt2/summary.json" --out "$sd/rep3"
  [ ! -e "$sd/rep3" ] || { echo "FAIL: report with one case's sweep twice wrote a folder"; fail=1; }
  "$bin" sweep monte-carlo --case r6-schuler --samples 4 --json "$sd/mc.json" >/dev/null
  expect 2 "give the summary.json of 'gyrobench sweep case'" -- report --from "$sd/v.json" --sweep "$sd/mc.json" --out "$sd/rep2"
  [ ! -e "$sd/rep2" ] || { echo "FAIL: report --sweep of a Monte Carlo wrote a folder"; fail=1; }
fi
expect 2 "not a parameter a sweep can vary" -- sweep case --case-file "$ex/zigzag-20-20.toml" --vary latitude_deg=0:60:4
expect 2 "is varied twice" -- sweep case --case-file "$ex/zigzag-20-20.toml" --vary s=0.01:0.02:2 --vary damping_time_min=5:10:2
expect 2 "give KEY=LO:HI:N" -- sweep case --case-file "$ex/zigzag-20-20.toml" --vary s=0.01:0.02
expect 2 "HI must be above LO" -- sweep case --case-file "$ex/zigzag-20-20.toml" --vary s=0.02:0.01:4
expect 2 "at s = -0.01: " -- sweep case --case-file "$ex/zigzag-20-20.toml" --vary s=-0.01:0.01:3 --out "$sd/never"
[ ! -e "$sd/never" ] || { echo "FAIL: sweep case wrote a folder for a refused grid"; fail=1; }
expect 2 "one or two --vary" -- sweep case --case-file "$ex/zigzag-20-20.toml" --vary s=0.01:0.02:2 --vary k=0.01:0.02:2 --vary r=0.01:0.02:2
expect 2 "this file has none" -- sweep case --case-file "$ex/zigzag-20-20.toml" --vary s=0.01:0.02:2 --samples 3
expect 2 "this file is the gyroframe's" -- sweep case --case-file "$ex/voyage-ishlinsky.toml" --vary s=0.01:0.02:2
rm -rf "$sd"
fi
if want track; then
# gyrobench track: the summary of a log and of a case file's track; --csv gives samples that read
# back as the same track (17 digits: the same speeds, and courses to the last bit of a degree);
# every refusal one line, exit 2.
ex=$(cd "$(dirname "$0")/../../examples/cases" && pwd)
td=$(mktemp -d)
out=$("$bin" track "$ex/tracks/voyage.nmea") || { echo "FAIL: track voyage.nmea exited $?"; fail=1; }
for want_line in "samples    1800 over 1800.0 s" "t = 0      2026-12-18T23:48:00Z" "stops      1 " "clock      RMC times" \
                 "dropped    165 (1 bad checksum, 164 empty field)" "skipped    258 (258 GSV)"; do
  grep -qF -- "$want_line" <<<"$out" || { echo "FAIL: track voyage.nmea: no '$want_line' in: $out"; fail=1; }
done
"$bin" track "$ex/voyage-nmea.toml" --csv >"$td/samples.csv" 2>"$td/summary.txt" || { echo "FAIL: track --csv"; fail=1; }
[ "$(head -1 "$td/samples.csv")" = "t_s,speed,course_deg,latitude_deg" ] || { echo "FAIL: track --csv header: $(head -1 "$td/samples.csv")"; fail=1; }
[ "$(wc -l <"$td/samples.csv")" = 1801 ] || { echo "FAIL: track --csv: $(wc -l <"$td/samples.csv") lines, expected 1801"; fail=1; }
grep -q "^samples    1800 " "$td/summary.txt" || { echo "FAIL: track --csv: the summary is not on stderr"; fail=1; }
cut -d, -f1-3 "$td/samples.csv" | sed '1s/.*/t_s,speed,course_deg/' >"$td/back.csv"
"$bin" track "$td/back.csv" --csv 2>/dev/null | tail -n +2 >"$td/again.csv"
cut -d, -f1-3 "$td/samples.csv" | tail -n +2 | cmp -s - "$td/again.csv" || { echo "FAIL: track --csv does not read back as itself"; fail=1; }
expect 2 "has no .manoeuvre. track" -- track "$ex/r4-rolling.toml"
expect 2 "the options are for a log given directly" -- track "$ex/voyage-nmea.toml" --gaps linear
cp "$ex/tracks/voyage.nmea" "$td/voyage.xyz"
expect 2 "is not known from its name" -- track "$td/voyage.xyz"
expect 0 "" -- track "$td/voyage.xyz" --format nmea0183
printf 't_s,speed,course_deg\n0,5,0\n100,5,0\n' >"$td/gap.csv"
expect 2 "gap.csv:3: a gap in the log" -- track "$td/gap.csv"
expect 0 "" -- track "$td/gap.csv" --gaps linear
expect 2 "--format must be" -- track "$td/gap.csv" --format kml
expect 2 "not a finite number" -- track "$td/gap.csv" --max-gap-s nan
expect 2 "not a finite number" -- track "$td/gap.csv" --hold-course-below-speed inf
expect 2 "--max-gap-s must be > 0" -- track "$td/gap.csv" --max-gap-s 0
expect 2 "--hold-course-below-speed must be >= 0" -- track "$td/gap.csv" --hold-course-below-speed -1
expect 2 "cannot be read" -- track "$td/none.nmea"
# A log refused at a line prints no sample (the CSV is never left partial on stdout).
"$bin" track "$td/gap.csv" --csv >"$td/partial.csv" 2>/dev/null && { echo "FAIL: track --csv of a gap exited 0"; fail=1; }
[ ! -s "$td/partial.csv" ] || { echo "FAIL: track --csv left $(wc -l <"$td/partial.csv") lines on stdout at a refusal"; fail=1; }
expect 2 "--time-source must be" -- track "$td/gap.csv" --time-source GSV
expect 2 "--vtg-epoch must be" -- track "$td/gap.csv" --vtg-epoch later
expect 2 "the options are for a log given directly" -- track "$ex/voyage-nmea.toml" --time-source RMC
rm -rf "$td"
fi
[ $ran = 1 ] || { echo "FAIL: no section '$only'"; fail=1; }
[ $fail = 0 ] && echo "cli: all checks passed${only:+ ($only)}"
exit $fail
