#!/usr/bin/env bash
# Nothing lost, nothing invented: the regression checks of the data-loss campaign, one block per
# defect it found (ctest runs each as its own test, cli_data.ITEM).  Each asserts exit codes and
# what is on disk afterwards.  Usage: cli_data_test.sh path/to/gyrobench SOURCE_DIR [ITEM].
set -u
bin=$(readlink -f "$1")
src=$(readlink -f "$2")
only=${3:-}
ran=0
want() { if [ -z "$only" ] || [ "$only" = "$1" ]; then ran=1; return 0; fi; return 1; }
fail=0
root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
io=$root/io
mkdir -p "$io"
say() { echo "FAIL: $*"; fail=1; }
ex=$src/examples/cases
# expect CODE PATTERN -- args...: the exit code and a one-line stderr holding PATTERN.  The
# timeout is a hang guard, not a timing assertion.
expect() {
  local code=$1 pattern=$2; shift 3
  local rc
  timeout 120 "$bin" "$@" >"$io/out" 2>"$io/err"; rc=$?
  if [ "$rc" != "$code" ]; then say "gyrobench $* exited $rc, expected $code ($(head -c 300 "$io/err"))"; return 1; fi
  if [ -n "$pattern" ] && ! grep -q -- "$pattern" "$io/err"; then say "gyrobench $*: stderr '$(head -c 300 "$io/err")' lacks '$pattern'"; fi
  return 0
}
tree_sum() { (cd "$1" && find . -printf '%p %y %s\n' | sort && find . -type f -exec cat {} + | md5sum) | md5sum; }
# The sample set of a sweep folder: every line of its sample shards, sorted.
samples_of() { cat "$1"/samples-*.jsonl 2>/dev/null | sort; }
wait_for_blocks() {  # wait_for_blocks DIR N: until N block records are there (at most 30 s)
  for _ in $(seq 1 600); do
    [ "$(cat "$1"/blocks-*.jsonl 2>/dev/null | wc -l)" -ge "$2" ] && return 0
    sleep 0.05
  done
  return 1
}

# ---- 1. two writers on one sweep folder: the second refused at once, naming the first ----------
if want 1; then
mc=(sweep monte-carlo --case r6-schuler --samples 20000 --block 50)
d=$root/mc1
"$bin" "${mc[@]}" --threads 1 --out "$d" >/dev/null 2>&1 &
first=$!
wait_for_blocks "$d" 5 || say "1: (setup) the first sweep wrote no blocks"
expect 2 "in use by another gyrobench sweep (pid $first" -- "${mc[@]}" --threads 1 --out "$d" --resume
expect 2 "in use by another gyrobench sweep" -- "${mc[@]}" --threads 1 --out "$d"
kill -9 $first 2>/dev/null; wait $first 2>/dev/null
[ -e "$d/summary.json" ] && say "1: the first sweep finished before the second was tried (nothing tested)"
# Two resumes started together (a requeued job beside the one still draining): one runs, the other
# is refused; after both, one more resume completes the set, each sample once.
"$bin" "${mc[@]}" --threads 1 --out "$d" --resume >"$io/a.out" 2>"$io/a.err" & a=$!
"$bin" "${mc[@]}" --threads 1 --out "$d" --resume >"$io/b.out" 2>"$io/b.err" & b=$!
wait $a; ra=$?; wait $b; rb=$?
[ "$ra:$rb" = "0:2" ] || [ "$ra:$rb" = "2:0" ] || say "1: two resumes at once exited $ra and $rb (one 0, one 2 expected)"
cat "$io/a.err" "$io/b.err" | grep -q "in use by another gyrobench sweep" || say "1: the refused resume does not say why"
expect 0 "" -- "${mc[@]}" --threads 2 --out "$d" --resume
grep -q "blocks done before, resumed" "$io/out" || say "1: the last resume did not resume: $(cat "$io/out")"
n=$(samples_of "$d" | wc -l); u=$(samples_of "$d" | sed 's/.*"index": *\([0-9]*\).*/\1/' | sort -u | wc -l)
[ "$n" = 20000 ] && [ "$u" = 20000 ] || say "1: $n sample lines, $u distinct samples (20000 of each expected)"
"$bin" "${mc[@]}" --threads 2 --out "$root/mc1-ref" >/dev/null 2>&1
cmp -s "$d/summary.json" "$root/mc1-ref/summary.json" || say "1: the summary differs from an uninterrupted run's"
cmp -s <(samples_of "$d") <(samples_of "$root/mc1-ref") || say "1: the samples differ from an uninterrupted run's"
fi

# ---- 2. a resume checks the shards: cut, padded, deleted, flipped, foreign ---------------------
if want 2; then
mc=(sweep monte-carlo --case r6-schuler --samples 3000 --block 30 --threads 2)
"$bin" "${mc[@]}" --out "$root/ref2" >/dev/null 2>&1 || say "2: (setup) the reference sweep failed"
"$bin" sweep monte-carlo --case r6-schuler --samples 3000 --block 30 --threads 2 --solver dopri5 --out "$root/other2" >/dev/null 2>&1
n=0
for damage in cut delete flip foreign; do
  n=$((n + 1))
  d=$root/d2-$damage
  cp -r "$root/ref2" "$d"
  rm "$d/summary.json"
  s=$(ls "$d"/samples-*.jsonl | head -1); b=${s/samples-/blocks-}
  case $damage in
    cut) truncate -s $(( $(stat -c %s "$s") / 2 )) "$s" ;;
    delete) rm "$s" ;;
    flip) printf 'X' | dd of="$s" bs=1 seek=$(( $(stat -c %s "$s") / 3 )) conv=notrunc 2>/dev/null ;;
    foreign) o=$(ls "$root/other2"/samples-*.jsonl | head -1); cp "$o" "$s"; cp "${o/samples-/blocks-}" "$b" ;;
  esac
  expect 0 "did not check and ran again" -- "${mc[@]}" --out "$d" --resume
  cmp -s "$d/summary.json" "$root/ref2/summary.json" || say "2: after a $damage shard the summary differs"
  cmp -s <(samples_of "$d") <(samples_of "$root/ref2") || say "2: after a $damage shard the samples differ"
  if grep -qaP '\x00' "$d"/samples-*.jsonl; then say "2: a $damage shard was padded with NUL bytes"; fi
done
fi

# ---- 3. a design sweep's identity covers the files its case file names ------------------------
if want 3; then
mkdir -p "$root/c3/tracks"
cp "$ex/zigzag-20-20.toml" "$root/c3/"
cp "$ex/tracks/zigzag-20-20.csv" "$root/c3/tracks/"
dz=(sweep case --case-file "$root/c3/zigzag-20-20.toml" --vary s=0.004:0.02:3 --out "$root/c3/d")
expect 0 "" -- "${dz[@]}"
cp "$root/c3/d/summary.json" "$io/summary3"
# The track edited (one speed changed) before a resume: another sweep, refused, nothing changed.
awk -F, 'NR == 6 { $2 = $2 + 1 } { print }' OFS=, "$ex/tracks/zigzag-20-20.csv" >"$root/c3/tracks/zigzag-20-20.csv"
before=$(tree_sum "$root/c3/d")
expect 2 "holds another sweep.*digest.*zigzag-20-20.csv" -- "${dz[@]}" --resume
[ "$(tree_sum "$root/c3/d")" = "$before" ] || say "3: a refused resume changed the sweep folder"
fi

# ---- 4. an output never replaces an input -------------------------------------------------------
if want 4; then
d=$root/c4
mkdir -p "$d/tracks"
cp "$ex/zigzag-20-20.toml" "$d/c.toml"
cp "$ex/tracks/zigzag-20-20.csv" "$d/tracks/"
ln -s tracks/zigzag-20-20.csv "$d/track-link.csv"
ln "$d/c.toml" "$d/hard-link.toml"
before=$(tree_sum "$d")
expect 2 "verify: --json: '$d/c.toml' is $d/c.toml, which this command reads" -- verify --case-file "$d/c.toml" --json "$d/c.toml"
expect 2 "which this command reads" -- verify --case-file "$d/c.toml" --json "$d/track-link.csv"
expect 2 "which this command reads" -- verify --case-file "$d/c.toml" --json "$d/hard-link.toml"
expect 2 "which this command reads" -- sweep case --case-file "$d/c.toml" --vary s=0.004:0.02:2 --json "$d/c.toml"
expect 2 "study: --out: $d holds" -- study "$d/c.toml" --out "$d"
expect 2 "study: --out: $d/tracks holds" -- study "$d/c.toml" --out "$d/tracks"
[ "$(tree_sum "$d")" = "$before" ] || say "4: a refused command changed the case file's folder"
# A sweep's own files are not outputs of --json.
mc=(sweep monte-carlo --case r6-schuler --samples 40 --block 10)
expect 0 "" -- "${mc[@]}" --out "$root/mc4"
before=$(tree_sum "$root/mc4")
for f in samples-00000.jsonl sweep.json summary.json new.json; do
  expect 2 "is inside the sweep folder" -- "${mc[@]}" --out "$root/mc4" --resume --json "$root/mc4/$f"
done
[ "$(tree_sum "$root/mc4")" = "$before" ] || say "4: a refused --json changed the sweep folder"
expect 0 "" -- "${mc[@]}" --out "$root/mc4" --resume   # still resumable
# A report replaces its folder: not the folder of its own inputs.
expect 0 "" -- verify --case r3-fixed-base --solver expm --json "$root/v4.json"
expect 0 "" -- report --from "$root/v4.json" --out "$root/r4"
cp "$root/v4.json" "$root/r4/results.json"
before=$(tree_sum "$root/r4")
expect 2 "report: --out: $root/r4 holds $root/r4/results.json" -- report --from "$root/r4/results.json" --out "$root/r4"
[ "$(tree_sum "$root/r4")" = "$before" ] || say "4: a refused report changed its folder"
# An empty name is no name.
expect 2 "an empty name" -- verify --case r3-fixed-base --solver expm --json ''
expect 2 "an empty name" -- "${mc[@]}" --out ''
expect 2 "an empty name" -- report --out ''
fi

# ---- 5. report folders by manifest: a user's file in one stops the report, whatever its name ----
if want 5; then
expect 0 "" -- verify --case r3-fixed-base --solver expm --json "$root/v5.json"
expect 0 "" -- report --from "$root/v5.json" --out "$root/r5"
grep -qx "index.md" "$root/r5/.gyrobench-report" || say "5: the manifest does not list index.md"
grep -qx "figures/r3-fixed-base-error-time.png" "$root/r5/.gyrobench-report" || say "5: the manifest does not list the figures"
for mine in my_measurements.csv figures/my_plot.png results.json.bak; do
  echo mine >"$root/r5/$mine"
  before=$(tree_sum "$root/r5")
  expect 2 "holds $mine, which the report there did not write" -- report --from "$root/v5.json" --out "$root/r5"
  [ "$(tree_sum "$root/r5")" = "$before" ] || say "5: report --out changed a folder holding $mine"
  rm "$root/r5/$mine"
done
expect 0 "" -- report --from "$root/v5.json" --out "$root/r5"   # only its own files: replaced
# A study folder and a design sweep's report/ keep the same rule.
expect 0 "" -- study "$ex/zigzag-20-20.toml" --out "$root/s5" --solver expm --repetitions 1
echo mine >"$root/s5/deviations-mine.csv"
expect 2 "holds deviations-mine.csv" -- study "$ex/zigzag-20-20.toml" --out "$root/s5" --solver expm --repetitions 1
[ -f "$root/s5/deviations-mine.csv" ] || say "5: study deleted a file of the user's"
# A report of an older gyrobench (its marker lists no files): refused, not guessed by names.
echo "This folder was written by gyrobench report; gyrobench report --out may replace it." >"$root/r5/.gyrobench-report"
expect 2 "written by an older gyrobench" -- report --from "$root/v5.json" --out "$root/r5"
fi

# ---- 6. every shipped example gets an answer from study and sweep case --------------------------
if want 6; then
for f in "$ex"/*.toml; do
  n=$(basename "$f" .toml)
  if grep -q 'model = "gyroframe"' "$f"; then  # the gyroframe: refused by both, with the reason
    expect 2 "study covers Roitenberg's vertical" -- study "$f" --out "$root/s6-$n" --solver expm --repetitions 1
    expect 2 "this file is the gyroframe's" -- sweep case --case-file "$f" --vary s=0.004:0.02:2
    continue
  fi
  expect 0 "" -- study "$f" --out "$root/s6-$n" --solver expm --repetitions 1
  grep -q '"max_tilt_arcmin"' "$root/s6-$n/study.json" || say "6: study of $n has no largest tilt"
  expect 0 "" -- sweep case --case-file "$f" --vary s=0.004:0.02:2 --json "$root/d6-$n.json"
done
# Without a velocity change (a straight run, a fixed base): W_m(inf) = 0, and no ratio to it.
for n in r3-straight-run r3-fixed-base; do
  grep -q '"W_m_inf_arcmin": 0.0,' "$root/s6-$n/study.json" || say "6: study of $n: W_m(inf) is not 0"
  grep -q '"max_W_over_W_m_inf":' "$root/s6-$n/study.json" && say "6: study of $n has a ratio to W_m(inf) = 0"
  grep -q '"largest_W_over_W_m_inf"' "$root/d6-$n.json" && say "6: the design sweep of $n has a ratio to W_m(inf) = 0"
done
fi

# A case file of Roitenberg's vertical on the track TRACK (relative to the file), settled at 60 N;
# its samples are far apart (100 s and more), interpolated linearly across (not refused as gaps).
track_case() {  # track_case FILE TRACK
  printf '%s\n' 'id = "t"' 'title = "t"' '[instrument]' 's = 0.01' 'free_period_min = 5' 'k = 0.02' \
    '[earth]' 'latitude_deg = 60' '[manoeuvre]' "track = \"$2\"" 'gaps = "linear"' '[initial]' 'settled = true' '[output]' \
    't_end_s = 600' >"$1"
}
# The largest tilt study reports for a case file (exact propagator).
tilt_of() { "$bin" study "$1" --out "$2" --solver expm --repetitions 1 >/dev/null 2>&1 && grep '"max_tilt_arcmin"' "$2/study.json"; }

# ---- 7. samples closer than the propagator resolves: refused naming file:line, never dropped ---
if want 7; then
d=$root/c7
mkdir -p "$d"
for gap in 100.000000000000001 100.00000000000001 100.0000001; do
  printf 't_s,speed,course_deg\n0,5,0\n100,5,0\n%s,5,90\n600,5,90\n' "$gap" >"$d/near.csv"
  track_case "$d/near.toml" near.csv
  expect 2 "near.csv:4: time" -- run --case-file "$d/near.toml" --solver expm
done
printf 't_s,speed,course_deg\n0,5,0\n100,5,0\n100.00001,5,90\n600,5,90\n' >"$d/near.csv"
expect 0 "" -- run --case-file "$d/near.toml" --solver expm   # 10 us apart: a real, fast turn
fi

# ---- 8. component tracks: a stop keeps its neighbours' course; a reversal passes through rest --
if want 8; then
d=$root/c8
mkdir -p "$d"
printf 't_s,v_north,v_east\n0,0,5\n100,0,5\n200,0,0\n300,0,5\n600,0,5\n' >"$d/comp.csv"
printf 't_s,speed,course_deg\n0,5,90\n100,5,90\n200,0,90\n300,5,90\n600,5,90\n' >"$d/sc.csv"
track_case "$d/comp.toml" comp.csv
track_case "$d/sc.toml" sc.csv
a=$(tilt_of "$d/comp.toml" "$d/s-comp"); b=$(tilt_of "$d/sc.toml" "$d/s-sc")
[ -n "$a" ] && [ "$a" = "$b" ] || say "8: a stop written as components ($a) is not the same motion as speed and course ($b)"
# A reversal 8 -> -8 m/s north in 10 s: the speed falls to rest and rises (largest speed 8, not a
# turn at 8 m/s); the same reversal written as speed and course through a stop gives nearly the
# same tilt.
printf 't_s,v_north,v_east\n0,8,0\n100,8,0\n110,-8,0\n600,-8,0\n' >"$d/rev.csv"
track_case "$d/rev.toml" rev.csv
expect 0 "" -- study "$d/rev.toml" --out "$d/s-rev" --solver expm --repetitions 1
grep -q '"largest_velocity_change_m_s": 16' "$d/s-rev/study.json" || say "8: the reversal's velocity change is not 16 m/s"
fi

# ---- 9. a roll frequency that is not finite: refused at load ------------------------------------
if want 9; then
d=$root/c9
mkdir -p "$d"
printf '%s\n' 'id = "r"' 'title = "r"' '[instrument]' 's = 0.01' 'free_period_min = 5' 'k = 0.02' '[manoeuvre]' \
  'speed = 5' '[[manoeuvre.segment]]' 'duration_s = 100' 'roll_period_s = 1e-308' 'roll_amp = 0.01' '[output]' \
  't_end_s = 50' >"$d/roll.toml"
for s in expm dopri5 cvode_bdf rk4; do
  "$bin" list | grep -q "$s" || continue
  expect 2 "roll_period_s = 1e-308 s gives a roll frequency 2 pi / T that is not a finite number" -- run --case-file "$d/roll.toml" --solver $s
done
fi

# ---- 10. a speed brought exactly to 0 is 0, not negative ----------------------------------------
if want 10; then
d=$root/c10
mkdir -p "$d"
printf '%s\n' 'id = "dec"' 'title = "dec"' '[instrument]' 's = 0.01' 'free_period_min = 5' 'k = 0.02' '[manoeuvre]' \
  'speed = 0.3' '[[manoeuvre.segment]]' 'duration_s = 3' 'accel = -0.1' '[[manoeuvre.segment]]' 'duration_s = 100' \
  '[output]' 't_end_s = 50' >"$d/dec.toml"
expect 0 "" -- run --case-file "$d/dec.toml" --solver expm
expect 0 "" -- verify --case-file "$d/dec.toml" --solver dopri5
# What the data say is still refused: a deceleration past rest.
sed 's/accel = -0.1/accel = -0.11/' "$d/dec.toml" >"$d/past.toml"
expect 2 "the speed becomes negative" -- run --case-file "$d/past.toml" --solver expm
# A track whose speed falls linearly to 0, written with six decimals (a log's rounding).
printf 't_s,speed,course_deg\n0,5.144444,10\n3791,0.005144,10\n3792,0.000000,10\n4000,0,10\n4100,3,10\n' >"$d/stop.csv"
track_case "$d/stop.toml" stop.csv
sed -i 's/t_end_s = 600/t_end_s = 4200/' "$d/stop.toml"
expect 0 "" -- run --case-file "$d/stop.toml" --solver expm
fi

# ---- 11. applicability and a work budget before any work ----------------------------------------
if want 11; then
sed 's/^t_end_s.*/t_end_s = 1e10/' "$ex/m5-gyroframe-merkin.toml" >"$root/long.toml"
expect 2 "not applicable" -- run --case-file "$root/long.toml" --solver expm
sed 's/^t_end_s.*/t_end_s = 1e18/' "$ex/m5-gyroframe-merkin.toml" >"$root/longer.toml"
expect 2 "" -- run --case-file "$root/longer.toml" --solver expm   # the range check ends (was: t += 10 forever)
fi

# ---- 12. only regular files are read, and at most their cap -----------------------------------
if want 12; then
expect 2 "/dev/zero: is not a regular file" -- run --case-file /dev/zero --solver expm
mkfifo "$root/fifo.toml"
expect 2 "fifo.toml: is not a regular file" -- verify --case-file "$root/fifo.toml"
mkdir -p "$root/c12"
sed 's|track = "tracks/zigzag-20-20.csv"|track = "/dev/zero"|' "$ex/zigzag-20-20.toml" >"$root/c12/zero.toml"
expect 2 "/dev/zero: is not a regular file (a device, a pipe or a socket); a track" -- study "$root/c12/zero.toml" --out "$root/c12/s"
# A track over its cap: refused before it is read; the key raises the cap.
{ echo "t_s,speed,course_deg"; seq 0 60000 | awk '{ printf "%d,5.000000,10.000000\n", $1 }'; } >"$root/c12/long.csv"
sed 's|track = "tracks/zigzag-20-20.csv"|track = "long.csv"\ntrack_max_mib = 1|' "$ex/zigzag-20-20.toml" >"$root/c12/long.toml"
expect 2 "long.csv: larger than 1 MiB, the limit for a track (\[manoeuvre\] track_max_mib raises it)" -- run --case-file "$root/c12/long.toml" --solver expm
sed -i 's|track_max_mib = 1|track_max_mib = 2|' "$root/c12/long.toml"
expect 0 "" -- run --case-file "$root/c12/long.toml" --solver expm
[ -e "$root/c12/s" ] && say "12: a refused study left its folder"
expect 2 "/dev/zero: is not a regular file" -- report --from /dev/zero --out "$root/c12/r"
mkfifo "$root/c12/fifo.json"
expect 2 "fifo.json: is not a regular file" -- report --bench "$root/c12/fifo.json" --out "$root/c12/r"
fi

# ---- 13. messages that name the cause; nothing unclear accepted silently ------------------------
if want 13; then
d=$root/c13
mkdir -p "$d"
printf '\xef\xbb\xbft_s,speed,course_deg\n0,5,0\n100,5,10\n' >"$d/bom.csv"   # a spreadsheet's BOM: read
track_case "$d/bom.toml" bom.csv
expect 0 "" -- run --case-file "$d/bom.toml" --solver expm
for cell in 1e-400 0x64 inf '+nan'; do
  printf 't_s,speed,course_deg\n0,5,0\n100,%s,10\n' "$cell" >"$d/cell.csv"
  track_case "$d/cell.toml" cell.csv
  expect 2 "cell.csv:3: field 2 '$cell' is" -- run --case-file "$d/cell.toml" --solver expm
done
expect 2 "outside double's range" -- run r3-fixed-base --solver rk4 --set alpha0=1e-400
sed 's/^s = .*/s = 1e-400/' "$ex/r3-fixed-base.toml" >"$d/under.toml"   # was taken as s = 0: no damping
expect 2 "under.toml:[0-9]*:[0-9]*: 1e-400 is outside double's range" -- run --case-file "$d/under.toml" --solver expm
printf 't_s,speed,course_deg\n0,5,0\n100,5\00099,10\n' >"$d/nul.csv"
track_case "$d/nul.toml" nul.csv
expect 2 "nul.csv:3: field 2 '5.x0099' is not a finite decimal number" -- run --case-file "$d/nul.toml" --solver expm
printf 't_s,speed,course_deg\n-1e308,5,0\n1e308,5,10\n' >"$d/span.csv"
track_case "$d/span.toml" span.csv
expect 2 "span.csv:3: time 1e+308 s is too far after the previous sample's" -- run --case-file "$d/span.toml" --solver expm
if "$bin" list | grep -q cvode_bdf; then
  expect 2 "CVODE needs atol > 0" -- run r3-fixed-base --solver cvode_bdf --atol 0
fi
expect 2 "needs 1000001 steps" -- run r3-fixed-base --solver rk4 --dt 0.0012
expect 2 "ballistic: --minimize-b: s = 1e+300 nu is out of range" -- ballistic --s-nu 1e300 --minimize-b
mkdir -p "$d/mine" && echo x >"$d/mine/notes.txt"
expect 2 "^gyrobench: study: --out" -- study "$ex/r3-fixed-base.toml" --out "$d/mine" --solver expm
printf '{"context": {}, "benchmarks": [{"name": "wp/r3-fixed-base/expm/exact", "run_name": "wp/r3-fixed-base/expm/exact", "run_type": "iteration", "cpu_time": Infinity, "time_unit": "us", "rel_error": 1e-15, "parameter": 0}]}' >"$d/b.json"
expect 2 "has cpu_time inf, not a positive finite time" -- report --out "$d/r" --bench "$d/b.json"
# A speed the tolerances cannot follow is the input's problem, said as such.
printf '%s\n' 'id = "fast"' 'title = "fast"' '[instrument]' 's = 0.01' 'free_period_min = 5' 'k = 0.02' \
  '[manoeuvre]' 'speed = 3e8' '[[manoeuvre.segment]]' 'duration_s = 100' '[output]' 't_end_s = 50' >"$d/fast.toml"
expect 2 "the case's states reach .* inputs this large are out of range" -- study "$d/fast.toml" --out "$d/sf" --solver dopri5 --repetitions 1
# solvers = [] and a solver twice: refused, not every solver, not twice.
cp "$ex/r3-fixed-base.toml" "$d/s.toml"
printf 'solvers = []\n' | cat - "$d/s.toml" >"$d/empty.toml"
expect 2 "solvers is empty" -- verify --case-file "$d/empty.toml"
printf 'solvers = ["expm", "dopri5", "expm"]\n' | cat - "$d/s.toml" >"$d/twice.toml"
expect 2 "solvers lists 'expm' twice" -- verify --case-file "$d/twice.toml"
# Control bytes in a title reach no report raw.
sed 's/^title = "\(.*\)"/title = "\1 \\u001b[31m red \\u0007"/' "$ex/r3-fixed-base.toml" >"$d/esc.toml"
grep -q 'u001b' "$d/esc.toml" || say "13: (setup) the title has no escape"
expect 0 "" -- study "$d/esc.toml" --out "$d/se" --solver expm --repetitions 1
if grep -qaP '[\x1b\x07]' "$d/se/index.md" "$d/se/index.html"; then say "13: a control byte of the title reached the report"; fi
grep -qa 'x1B\[31m red' "$d/se/index.md" || say "13: the title's escape is not shown as \\x1B"
fi

# ---- 14. no file of a sweep folder opened through a link ------------------------------------------
# A link planted in a sweep folder, under the name of each file a sweep makes there (its two
# locks, its settings, its shards, its summary), is refused naming it, before any work; the file
# it points to is not touched, and a dangling one's target is not created.
if want 14; then
d=$root/l14
mkdir -p "$d"
echo "mine" >"$d/victim"
for name in sweep.lock ranks.lock; do
  mkdir -p "$d/new-$name" && ln -s "$d/victim" "$d/new-$name/$name"
  expect 2 "new-$name/$name is a symbolic link" -- sweep ballistic-grid --points 16 --out "$d/new-$name"
  mkdir -p "$d/dangling-$name" && ln -s "$d/nowhere-$name" "$d/dangling-$name/$name"
  expect 2 "dangling-$name/$name is a symbolic link" -- sweep ballistic-grid --points 16 --out "$d/dangling-$name"
  [ -e "$d/nowhere-$name" ] && say "14: a dangling $name created its target"
done
# A whole sweep, then each of its files replaced by a link and the sweep resumed.
expect 0 "" -- sweep ballistic-grid --points 16 --block 4 --out "$d/done"
for name in sweep.lock ranks.lock sweep.json summary.json blocks-00000.jsonl samples-00000.jsonl; do
  [ -f "$d/done/$name" ] || { say "14: the sweep made no $name"; continue; }
  rm -rf "$d/res" && cp -r "$d/done" "$d/res"
  cp "$d/res/$name" "$d/victim" && ln -sf "$d/victim" "$d/res/$name"
  before=$(md5sum <"$d/victim")
  expect 2 "res/$name is a symbolic link" -- sweep ballistic-grid --points 16 --block 4 --out "$d/res" --resume
  [ "$(md5sum <"$d/victim")" = "$before" ] || say "14: resuming with $name a link changed its target"
done
fi

# ---- 15. memory bounded by what a reader holds ---------------------------------------------------
# A GPX is parsed whole: its text and its nodes (about six times the file) count against the
# track's cap, so a 0.458 MiB GPX is refused under a cap of 1 MiB and read under 4.  A line
# without a newline is refused at its line number past 1 MiB, not held whole.  Memory that runs
# out (a virtual-memory limit below what the parse needs) is exit 1 naming the file.
if want 15; then
d=$root/m15
mkdir -p "$d"
python3 - "$d" <<'PY'
import sys
d = sys.argv[1]
def gpx(name, n):  # n points 0.2 s apart
    with open(d + "/" + name, "w") as f:
        f.write('<?xml version="1.0"?>\n<gpx version="1.1" creator="t"><trk><trkseg>\n')
        for i in range(n):
            t = 0.2 * i
            f.write('<trkpt lat="%.7f" lon="5.0"><time>2026-12-18T%02d:%02d:%06.3fZ</time></trkpt>\n'
                    % (60 + i * 1e-6, int(t) // 3600, int(t) // 60 % 60, t % 60))
        f.write("</trkseg></trk></gpx>\n")
gpx("g.gpx", 6000)
gpx("oom.gpx", 130000)
with open(d + "/long.csv", "w") as f:
    f.write("t_s,speed,course_deg\n0,5,0\n" + "1" * (2 << 20) + "\n")
with open(d + "/long.nmea", "w") as f:
    f.write("$GPRMC," + "9" * (2 << 20) + "\n")
PY
for cap in 1 4; do
  track_case "$d/g$cap.toml" g.gpx
  sed -i "s/^gaps = .*/&\ntrack_max_mib = $cap/; s/^t_end_s = .*/t_end_s = 1000/" "$d/g$cap.toml"
done
expect 2 "g.gpx: its parse would hold more than the track's cap of 1 MiB: 0.458 MiB of text" -- run --case-file "$d/g1.toml" --solver expm
expect 0 "" -- run --case-file "$d/g4.toml" --solver expm
track_case "$d/long.toml" long.csv
expect 2 "long.csv:3: a line longer than 1 MiB" -- run --case-file "$d/long.toml" --solver expm
expect 2 "long.nmea:1: a line longer than 1 MiB" -- track "$d/long.nmea"
# AddressSanitizer reserves terabytes of address space, so a virtual-memory limit stops its
# runtime before main: this check runs in the builds without it.
if ! nm "$bin" 2>/dev/null | grep -q __asan_init; then
  # 30 MB of address space: the program needs under 20, the parse of this 10 MB GPX about 60.
  (ulimit -v 30000; exec "$bin" track "$d/oom.gpx") >"$io/out" 2>"$io/err"
  rc=$?
  [ $rc = 1 ] && grep -q "^gyrobench: error: out of memory reading .*oom.gpx$" "$io/err" ||
    say "15: out of memory: exit $rc, $(head -c 300 "$io/err")"
fi
fi

# ---- 16. every message names its cause, in the words of the front end used -----------------------
if want 16; then
d=$root/w16
mkdir -p "$d"
# Spans the time line cannot resolve: refused naming the key (were "lti segments do not cover the
# time line", an internal error, and 242 rows with 2 distinct times, exit 0).
sed 's/^duration_s = \[60, 300\]/duration_s = [1e-300, 1e-300]/' "$ex/random-turns.toml" >"$d/tiny.toml"
expect 2 "tiny.toml:[0-9]*:[0-9]*: \[random_manoeuvre\].duration_s must be \[lo, hi\] with lo at least 1e-06 s" -- \
  sweep case --case-file "$d/tiny.toml" --vary s=0.002:0.04:2 --samples 2
sed 's/^t_end_s = .*/t_end_s = 5e-324/' "$ex/r3-fixed-base.toml" >"$d/tend.toml"
expect 2 "tend.toml:[0-9]*:[0-9]*: \[output\].t_end_s = 5e-324 s gives 240 intervals" -- run --case-file "$d/tend.toml" --solver expm
# A benchmark row with a negative error (was accepted).
printf '{"context": {}, "benchmarks": [{"name": "wp/r3-fixed-base/expm/exact", "run_name": "wp/r3-fixed-base/expm/exact", "run_type": "iteration", "cpu_time": 3, "time_unit": "us", "rel_error": -1, "parameter": 0}]}' >"$d/neg.json"
expect 2 "has rel_error -1.0; a relative error is >= 0" -- report --out "$d/r" --bench "$d/neg.json"
# A case file's case has no parameters (was "has no parameter 's' (it accepts:)").
expect 2 "has no parameters, so none named 's' (a case file's values are the keys in the file" -- \
  run --case-file "$ex/r3-fixed-base.toml" --solver expm --set s=0.1
# Text gyrobench does not read, said as such (were a garbled header and the whole file as one line).
printf 't_s,speed,course_deg\n0,5,0\n100,5,10\n' | iconv -t UTF-16 >"$d/u16.csv"
expect 2 "u16.csv:1: the file is UTF-16 text" -- track "$d/u16.csv"
printf 't_s,speed,course_deg\n0,5,0\n100,5,10\n' | iconv -t UTF-16LE >"$d/u16le.csv"
expect 2 "u16le.csv:1: the first line has NUL bytes" -- track "$d/u16le.csv"
printf 't_s,speed,course_deg\r0,5,0\r100,5,10\r' >"$d/cr.csv"
expect 2 "cr.csv:1: the lines end in CR alone" -- track "$d/cr.csv"
printf '$GPRMC,000000,A,6000.000,N,00500.000,E,12.0,45.0,181226,,,A*6B\r$GPRMC,000001,A,6000.000,N,00500.000,E,12.0,45.0,181226,,,A*6A\r' >"$d/cr.nmea"
expect 2 "cr.nmea:1: the sentences end in CR alone" -- track "$d/cr.nmea"
# Routes and waypoints are not a track (was "0 <trkpt> with a time" alone).
printf '<?xml version="1.0"?>\n<gpx version="1.1" creator="t"><rte><rtept lat="60" lon="5"/><rtept lat="60.1" lon="5"/></rte><wpt lat="1" lon="1"/></gpx>\n' >"$d/rte.gpx"
expect 2 "its 3 <rtept> and <wpt> are not read" -- track "$d/rte.gpx"
# gyrobench track names its own options (was [manoeuvre] max_gap_s and track_format).
printf 't_s,speed,course_deg\n0,5,0\n100,5,10\n200,5,10\n' >"$d/gap.csv"
expect 2 "; --max-gap-s raises the limit, --gaps straight holds the velocity through it, --gaps linear" -- track "$d/gap.csv"
cp "$d/gap.csv" "$d/gap.dat"
expect 2 "give --format csv, nmea0183 or gpx" -- track "$d/gap.dat"
track_case "$d/gap.toml" gap.csv
sed -i '/^gaps = /d' "$d/gap.toml"
expect 2 "; \[manoeuvre\] max_gap_s raises the limit, gaps = \"straight\"" -- run --case-file "$d/gap.toml" --solver expm
# A derived atol below the smallest normal double (reached CVODE as CV_CONV_FAILURE).
expect 2 "the derived atol = rtol x state scale = 1e-10 x 1e-299 = 1e-309 is below the smallest normal double" -- \
  run r3-fixed-base --solver dopri5 --rtol 1e-10 --set alpha0=1e-299 --set beta0=0 --set gamma0=0 --set U=0
# A log given as the case file (was TOML's "expected keys, tables, whitespace or comments").
for f in gap.csv rte.gpx cr.nmea; do
  expect 2 "$f: is a voyage log (.*), not a case file: a case file (TOML, docs/case-files.md) names it as \[manoeuvre\] track = \"$f\"" -- \
    run --case-file "$d/$f" --solver expm
done
# A delimiter of two UTF-8 bytes (was "must be one character"); a top-level key by its own name (was "the file.solvers").
track_case "$d/delim.toml" gap.csv
printf '%s\n' '[track]' 'time = "t_s"' 'speed = "speed"' 'course = "course_deg"' 'delimiter = "§"' >>"$d/delim.toml"
expect 2 '\[track\].delimiter = "§" is a character of 2 bytes in UTF-8; the delimiter is one ASCII character' -- \
  run --case-file "$d/delim.toml" --solver expm
{ echo 'solvers = 3'; cat "$ex/r3-fixed-base.toml"; } >"$d/solvers.toml"
expect 2 "solvers.toml:1:11: solvers must be an array of solver ids" -- run --case-file "$d/solvers.toml" --solver expm
fi

[ $ran = 1 ] || { echo "FAIL: no item '$only'"; fail=1; }
[ $fail = 0 ] && echo "cli data: all checks passed${only:+ (item $only)}"
exit $fail
