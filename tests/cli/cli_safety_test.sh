#!/usr/bin/env bash
# Regression tests of the first bad-input campaign: nothing lost, nothing run, nothing
# wrong with exit 0.  Each numbered block is one defect that campaign found.  Every check
# asserts the exit code, that stdout carries no inf/nan, and (items 1-3, 9, 10) that nothing
# around the target changed.  Usage: cli_safety_test.sh path/to/gyrobench [ITEM]: with ITEM
# (a number), that item alone (ctest runs each as its own test, cli_safety.ITEM).
set -u
bin=$(readlink -f "$1")
only=${2:-}
ran=0
want() { if [ -z "$only" ] || [ "$only" = "$1" ]; then ran=1; return 0; fi; return 1; }
fail=0
root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
work=$root/t   # the folders the commands are pointed at (fingerprinted)
io=$root/io    # each command's stdout and stderr
mkdir -p "$work" "$io"
say() { echo "FAIL: $*"; fail=1; }
nonfinite='(^|[^a-z_(])[-+]?(inf|nan|infinity)([^a-z_)]|$)'

# check CODE PATTERN -- args...: exit code, one-line stderr matching PATTERN (for codes 1 and 2),
# stdout free of inf/nan words.  A hang guard (timeout 60 s) turns a runaway into a failure;
# it is not a timing assertion.
check() {
  local code=$1 pattern=$2; shift 3
  local rc
  timeout 60 "$bin" "$@" >"$io/out" 2>"$io/err"; rc=$?
  if [ "$rc" != "$code" ]; then say "gyrobench $* exited $rc, expected $code ($(head -c 300 "$io/err"))"; return; fi
  if [ -n "$pattern" ] && ! grep -q -- "$pattern" "$io/err"; then say "gyrobench $*: stderr '$(head -c 300 "$io/err")' lacks '$pattern'"; fi
  if [ "$code" != 0 ] && [ "$(wc -l <"$io/err")" -gt 1 ] && [ -z "${MULTILINE_OK:-}" ]; then say "gyrobench $*: message is not one line: $(cat "$io/err")"; fi
  # A number printed as inf or nan (printf's spelling); "W_m(inf)", the name of W_m(oo), is not one.
  if grep -Eqi -- "$nonfinite" "$io/out"; then say "gyrobench $*: stdout has a non-finite number: $(grep -Ei -- "$nonfinite" "$io/out" | head -2)"; fi
}
# A fingerprint of a folder tree (names, sizes, contents) to prove it was not touched.
tree_sum() { (cd "$1" && find . -printf '%p %y %s\n' | sort && find . -type f -exec cat {} + | md5sum) | md5sum; }

# ---- 1. --out DIR that is not a report: refused, its files untouched ------------------------
if want 1; then
thesis=$work/thesis
mkdir -p "$thesis/chapters"
echo "my thesis" > "$thesis/thesis.tex"
echo "chapter 1" > "$thesis/chapters/one.tex"
before=$(tree_sum "$work")
check 2 "not a gyrobench report" -- report --out "$thesis"
(cd "$thesis" && check 2 "not a gyrobench report" -- report --out .)
[ "$(tree_sum "$work")" = "$before" ] || say "1: report --out touched a folder that is not a report"

fi

# ---- 2. --out FILE or a device: refused, the file kept ---------------------------------------
if want 2; then
echo "precious" > "$work/notes.txt"
before=$(tree_sum "$work")
check 2 "not a folder" -- report --out "$work/notes.txt"
check 2 "not a folder" -- report --out /dev/null
[ -c /dev/null ] || say "2: /dev/null is no longer a character device"
[ "$(tree_sum "$work")" = "$before" ] || say "2: report --out FILE changed something"

fi

# ---- 3. benchmark names that would be shell or gnuplot commands: refused, nothing run --------
if want 3; then
mkdir -p "$work/b3"
for name in "wp/<touch $work/pwned1/expm/exact" "wp/r3-fixed-base/\`touch $work/pwned2\`/exact" \
            'wp/r3-fixed-base/dopri5/rtol=1e-04\nsystem \"touch PWNED\"'; do
  printf '{"context": {}, "benchmarks": [{"name": "%s", "run_name": "%s", "run_type": "iteration", "cpu_time": 3.9, "time_unit": "us", "rel_error": 1e-9, "parameter": 0}]}\n' \
    "$name" "$name" > "$work/b3/bench.json"
  before=$(tree_sum "$work")
  check 2 "not a plain name" -- report --out "$work/b3/rep" --bench "$work/b3/bench.json"
  [ "$(tree_sum "$work")" = "$before" ] || say "3: a crafted --bench changed files ($name)"
done
ls "$work"/pwned* PWNED 2>/dev/null && say "3: a benchmark name ran a command"

fi

# ---- 4. a step count beyond a long: refused, not one step over the interval ------------------
if want 4; then
check 2 "step budget" -- run r3-fixed-base --solver rk4 --dt 1e-16
check 2 "step budget" -- run r3-fixed-base --solver adams_bashforth_moulton --dt 1e-300

fi

# ---- 5. the aperiodic limit: continuous (B = 2 at s = 2 nu, kr = nu^2, from both sides) -------
if want 5; then
for kr in 1 1.000000000001 0.999999999999 1.000000001; do
  check 0 "" -- ballistic --s-nu 2 --kr-nu2 $kr --json
  grep -q '"B": 1.99999999\|"B": 2,\|"B": 2.0,\|"B": 2.00000000' "$io/out" || say "5: B at s = 2, kr = $kr: $(grep '"B"' "$io/out")"
done
check 0 "" -- ballistic --s-nu 12 --kr-nu2 36 --json
grep -q '"B": 2.3945' "$io/out" || say "5: B at s = 12, kr = 36: $(grep '"B"' "$io/out")"

fi

# ---- 6. inputs that used to print inf: refused or finite --------------------------------------
if want 6; then
check 2 "out of range" -- ballistic --s-nu 1 --period-min 1e-308
check 2 "outside the range" -- ballistic --s-nu 1.73 --kr-nu2 2 --vm 1e308
check 0 "" -- ballistic --s-nu 1e-17 --kr-nu2 2       # 1 - D by expm1: finite
check 2 "out of range" -- run r3-fixed-base --solver rk4 --set alpha0=1e308
check 2 "out of range" -- run r3-straight-run --solver rk4 --set v=1e308
check 2 "out of range" -- run r3-fixed-base --solver rk4 --set k=1e-308
check 1 "diverged" -- run r2-nutation --solver dopri5 --rtol 0.999999

fi

# ---- 7. a refused document is not half written -------------------------------------------------
if want 7; then
check 2 "" -- run r3-fixed-base --solver expm --set alpha0=1e308 --json
[ -s "$io/out" ] && say "7: run --json wrote output before refusing"
check 2 "" -- ballistic --s-nu 1.73 --kr-nu2 2 --vm 1e308 --json
[ -s "$io/out" ] && say "7: ballistic --json wrote output before refusing"

fi

# ---- 8. a failed write is exit 1 -----------------------------------------------------------------
if want 8; then
if [ -w /dev/full ]; then
  for args in "list" "list --json" "run r3-fixed-base --solver expm" "run r3-fixed-base --solver expm --json" \
              "ballistic --s-nu 1.73 --kr-nu2 2" "verify --case r3-fixed-base --solver expm" "--help"; do
    # shellcheck disable=SC2086
    timeout 60 "$bin" $args >/dev/full 2>"$io/err"; rc=$?
    [ $rc = 1 ] || say "8: gyrobench $args >/dev/full exited $rc"
    grep -q "cannot write to standard output" "$io/err" || say "8: gyrobench $args >/dev/full: $(cat "$io/err")"
  done
  check 1 "cannot write /dev/full" -- sweep ballistic-grid --points 16 --threads 1 --json /dev/full
fi

fi

# ---- 9. --json naming a folder: refused before the work, nothing left --------------------------
if want 9; then
mkdir -p "$work/d9"
before=$(tree_sum "$work")
check 2 "is a folder" -- verify --case r3-fixed-base --json "$work/d9"
check 2 "is a folder" -- sweep ballistic-grid --points 16 --json "$work/d9"
check 2 "does not exist" -- verify --case r3-fixed-base --json "$work/nowhere/v.json"
[ "$(tree_sum "$work")" = "$before" ] || say "9: a refused --json left files"
check 0 "" -- verify --case r3-fixed-base --solver expm --json "$work/d9/v.json"
[ "$(ls -A "$work/d9")" = "v.json" ] || say "9: verify --json left more than its file: $(ls -A "$work/d9")"

fi

# ---- 10. interrupted reports: the old report kept, no temporary folder left ------------------
if want 10; then
r10=$work/r10
mkdir -p "$r10/rep"
printf '%s\n%s\n' "This folder was written by gyrobench; gyrobench may replace it. The files it wrote (anything else here stops gyrobench from replacing it):" index.md > "$r10/rep/.gyrobench-report"
echo "# old report" > "$r10/rep/index.md"
echo "mine" > "$r10/neighbour.txt"
before=$(tree_sum "$r10")
wait_for() {  # wait_for GLOB: until a path matching it exists (at most 20 s)
  for _ in $(seq 200); do compgen -G "$1" >/dev/null && return 0; sleep 0.1; done; return 1
}
for sig in INT TERM HUP; do
  "$bin" report --out "$r10/rep" >/dev/null 2>"$io/err" & pid=$!
  wait_for "$r10/.rep.tmp-$pid/.gyrobench-report" || say "10: report never created its temporary folder"
  kill -s $sig $pid; wait $pid; rc=$?
  [ $rc -ge 128 ] || say "10: report after $sig exited $rc"
  [ "$(tree_sum "$r10")" = "$before" ] || say "10: after $sig the folder differs: $(ls -A "$r10")"
done
# KILL leaves the temporary folder; the next report removes it (its process is dead).
"$bin" report --out "$r10/rep" >/dev/null 2>&1 & pid=$!
wait_for "$r10/.rep.tmp-$pid/.gyrobench-report"; kill -KILL $pid; wait $pid 2>/dev/null
[ -d "$r10/.rep.tmp-$pid" ] || say "10: (setup) KILL left no temporary folder"
"$bin" report --out "$r10/rep" >/dev/null 2>"$io/err" & pid2=$!
for _ in $(seq 200); do [ -d "$r10/.rep.tmp-$pid" ] || break; sleep 0.1; done
wait_for "$r10/.rep.tmp-$pid2/.gyrobench-report"; kill -TERM $pid2; wait $pid2
[ -d "$r10/.rep.tmp-$pid" ] && say "10: the stale folder of the killed report was not removed"
[ "$(tree_sum "$r10")" = "$before" ] || say "10: after KILL and a rerun the folder differs: $(ls -A "$r10")"
# A stale-looking folder without the marker is not ours: left alone.
mkdir -p "$r10/.rep.tmp-999999999"
"$bin" report --out "$r10/rep" >/dev/null 2>&1 & pid=$!
wait_for "$r10/.rep.tmp-$pid/.gyrobench-report"; kill -TERM $pid; wait $pid
[ -d "$r10/.rep.tmp-999999999" ] || say "10: a folder without the marker was removed"
rmdir "$r10/.rep.tmp-999999999"

fi

# ---- 11. text that is not valid UTF-8 or has control bytes: refused ----------------------------
if want 11; then
printf '{"context": {"x": "\\ud800\\u0041"}, "benchmarks": []}' > "$work/b11.json"
check 2 "surrogate U+D800..U+DBFF must be followed by U+DC00..U+DFFF" -- report --out "$work/r11" --bench "$work/b11.json"
printf '{"context": {"x": "a\001b"}, "benchmarks": []}' > "$work/b11.json"
check 2 "control character" -- report --out "$work/r11" --bench "$work/b11.json"
printf '{"context": {"x": "a\000b"}, "benchmarks": []}' > "$work/b11.json"
check 2 "control character" -- report --out "$work/r11" --bench "$work/b11.json"
[ -e "$work/r11" ] && say "11: a refused --bench file left a report"

fi

# ---- 12. (5.3) checked along the motion, not only at t = 0 -------------------------------------
if want 12; then
check 2 "along the motion" -- run m5-gyroframe-merkin --solver dopri5 --set B=11
check 2 "along the motion" -- run m5-gyroframe-merkin --solver rk4 --set chi_deg=280
check 2 "along the motion" -- run m5-gyroframe-merkin --solver rk4 --set chi_deg=-80

fi

# ---- 13. work bounded by the domain ------------------------------------------------------------
if want 13; then
check 2 "from 1 to 1000" -- run r7-worst-case --solver expm --set reversals=1e6
check 0 "" -- run r7-worst-case --solver expm --set reversals=1000

fi

# ---- 14. the step budget fails fast (a hang guard, not a timing check) -------------------------
if want 14; then
check 1 "step limit" -- run m5-gyroframe-merkin --solver dopri5 --atol 0
check 2 "from 1 to 100000" -- run m1-deflection --solver dopri5 --set n_out=1e6
# The rerun campaign's one hang: a pole check stepping t += T/50 with T/50 = 0 (T = 5e-324).
check 0 "" -- run m2-kinematics --solver dopri5 --set T=5e-324

fi

# ---- 15. applicability before any work ---------------------------------------------------------
if want 15; then
check 2 "not applicable" -- sweep monte-carlo --case m2-kinematics --samples 20000

fi

# ---- 16. the derived atol named ----------------------------------------------------------------
if want 16; then
check 2 "derived atol" -- run r3-fixed-base --solver dopri5 --set alpha0=1e10

fi

# ---- 17. messages that name the input ----------------------------------------------------------
if want 17; then
check 2 "T = 1e+308" -- run r7-worst-case --solver expm --set T=1e308
check 2 "kr_nu2 = 1e+308" -- run r7-worst-case --solver expm --set kr_nu2=1e308
check 2 "g = 1e+308" -- run r7-worst-case --solver expm --set g=1e308
check 2 "R = 1e-308" -- run r7-worst-case --solver expm --set R=1e-308
check 2 "too long for one matrix exponential" -- run r3-straight-run --solver expm --set T=1e308 --set v=1e-308
check 2 "B = 1e-308" -- run m5-gyroframe-merkin --solver dopri5 --set B=1e-308
check 2 "v = 1e+308" -- run m5-gyroframe-merkin --solver dopri5 --set v=1e308
near=$(awk 'BEGIN { printf "%.17g", 2 * 3.141592653589793 / sqrt(0.0004 * (1 + 1e-10)) }')
check 2 "close to the free frequency" -- run r4-rolling --solver expm --set s=0 --set roll_period="$near"
if "$bin" list | grep -q cvode_bdf; then
  check 0 "" -- run r3-fixed-base --solver cvode_bdf --set T=5e-324
fi

fi

# ---- 18. usage messages ------------------------------------------------------------------------
if want 18; then
check 2 "sweep monte-carlo: --case is required" -- sweep monte-carlo
mkdir -p "$work/d18"
check 2 "is a folder" -- report --out "$work/r18" --bench "$work/d18"
printf '{"context": {}, "benchmarks": [{"name": "wp/r3-fixed-base/expm/exact", "run_name": "wp/r3-fixed-base/expm/exact", "run_type": "iteration", "cpu_time": Infinity, "time_unit": "us", "rel_error": 1e-15, "parameter": 0}]}' > "$work/b18.json"
check 2 "not a positive finite time" -- report --out "$work/r18" --bench "$work/b18.json"
check 2 "too long" -- report --out "$work/$(printf 'x%.0s' $(seq 300))"
[ -e "$work/r18" ] && say "18: a refused report left a folder"

fi

# ---- 19. no silent truncation, no silent repeats -----------------------------------------------
if want 19; then
check 2 "not a whole number" -- sweep ballistic-grid --points 4.5
check 2 "not a whole number" -- sweep ballistic-grid --threads 1.5
check 2 "not a whole number" -- sweep monte-carlo --case r6-schuler --samples 1.5
check 2 "from 0 to 3" -- run m5-gyroframe-merkin --solver dopri5 --set motion=0.5
check 2 "--solver is given more than once" -- run r3-fixed-base --solver rk4 --solver dopri5
check 2 "given twice" -- run r3-fixed-base --solver rk4 --set k=0.02 --set k=0.03

fi

# ---- 20. readable output -----------------------------------------------------------------------
if want 20; then
check 0 "" -- list
grep -E '^  [a-z0-9-]+(exact|asymptotic|invariant)' "$io/out" && say "20: list runs an id into its kind"
check 0 "" -- ballistic --s-nu 1e-300 --kr-nu2 2
awk 'length($0) > 200 { bad = 1 } END { exit !bad }' "$io/out" && say "20: ballistic printed a line over 200 characters"

fi

# ---- 21. report --from: stored results, read whole before anything is written ------------------
if want 21; then
check 0 "" -- verify --case r3-fixed-base --solver expm --json "$work/v21.json"
head -c 2000 "$work/v21.json" > "$work/v21-truncated.json"
sed 's/"schema_version": 1/"schema_version": 7/' "$work/v21.json" > "$work/v21-v7.json"
sed 's/"verdict": "pass"/"verdict": 3/' "$work/v21.json" > "$work/v21-type.json"
before=$(tree_sum "$work")
check 2 "v21-truncated.json: .*parse error" -- report --from "$work/v21-truncated.json" --out "$work/r21"
check 2 "v21-v7.json: schema_version 7" -- report --from "$work/v21-v7.json" --out "$work/r21"
check 2 "v21-type.json: checks\[0\]: field 'verdict'" -- report --from "$work/v21-type.json" --out "$work/r21"
check 2 "cannot be read" -- report --from "$work/none.json" --out "$work/r21"
[ "$(tree_sum "$work")" = "$before" ] || say "21: a refused --from touched the folder"
# A good file: the report of that case alone, drawn from the file (its figures among them).
check 0 "" -- report --from "$work/v21.json" --out "$work/r21"
grep -q '^### r3-fixed-base' "$work/r21/index.md" || say "21: the report lacks the stored case"
grep -q '^### r4-rolling' "$work/r21/index.md" && say "21: the report has a case the file does not"
[ -f "$work/r21/figures/r3-fixed-base-error-time.png" ] || say "21: the error-time figure was not drawn"

fi

[ $ran = 1 ] || { echo "FAIL: no item '$only'"; fail=1; }
[ $fail = 0 ] && echo "cli safety: all checks passed${only:+ (item $only)}"
exit $fail
