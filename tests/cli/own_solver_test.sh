#!/usr/bin/env bash
# gyrobench as a library: install this build into a folder of the build tree,
# build examples/own-solver against the install with find_package(gyrobench), and verify its
# Tsit5 by the rules every built-in solver meets.  Usage: own_solver_test.sh BUILD_DIR
# SOURCE_DIR CXX_COMPILER BUILD_TYPE
set -u
build=$(cd "$1" && pwd); src=$(cd "$2" && pwd); cxx=$3; type=$4
work=$build/own-solver-test
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/install" >"$work/install.log" 2>&1 || { echo "FAIL: install"; tail -5 "$work/install.log"; exit 1; }
# The install holds the public headers only, and each compiles on its own against the install.
bash "$src/tests/install_headers_test.sh" "$src" "$work/install/include" || exit 1
inc=$work/install/include
check_header() {
  echo "#include <$1>" | "$cxx" -std=c++20 -fsyntax-only -x c++ -I"$inc" -I/usr/include/eigen3 - \
    2>"$work/header-${1//\//_}.log" || echo "FAIL: the installed $1 does not compile on its own"
}
export -f check_header
export cxx inc work
(cd "$inc" && find gyrobench -name '*.hpp' | sort) | xargs -P2 -n1 bash -c 'check_header "$0"' >"$work/headers.txt"
! grep -q FAIL "$work/headers.txt" || { cat "$work/headers.txt"; exit 1; }
cmake -S "$src/examples/own-solver" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/install" \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE="$type" >"$work/configure.log" 2>&1 ||
  { echo "FAIL: configure against the install"; tail -20 "$work/configure.log"; exit 1; }
cmake --build "$work/build" -j2 >"$work/build.log" 2>&1 || { echo "FAIL: build"; grep -m5 -A3 error "$work/build.log"; exit 1; }
bin=$work/build/gyrobench-tsit5
"$bin" list | grep -q '^  tsit5 ' || { echo "FAIL: tsit5 not listed"; exit 1; }
"$bin" verify --solver tsit5 >"$work/verify.txt" 2>/dev/null; rc=$?
rows=$(awk '$2 == "tsit5"' "$work/verify.txt")
n=$(printf '%s\n' "$rows" | grep -c .)
# Every row passes, but where a case is exact to rounding for the method (the same work meets
# every rtol: the tolerance rule is not measurable there); then it must pass that rule elsewhere.
bad=$(printf '%s\n' "$rows" | awk '$4 != "pass" && !($3 == "tolerance" && /not measurable on this case/)')
printf '%s\n' "$rows" | awk '$3 == "tolerance" && $4 == "pass"' | grep -q . ||
  { echo "FAIL: tsit5 passes the tolerance rule on no case"; exit 1; }
fail=0
[ $rc = 0 ] || { echo "FAIL: verify --solver tsit5 exited $rc"; fail=1; }
[ "$n" -ge 20 ] || { echo "FAIL: only $n tsit5 rows"; fail=1; }
[ -z "$bad" ] || { echo "FAIL: tsit5 rows not passing:"; echo "$bad"; fail=1; }
# The tolerance rule of an adaptive solver: the fitted slope of error against rtol >= 0.5.
printf '%s\n' "$rows" | awk '$3 == "tolerance" && $5 == "slope" { if ($6 < 0.5) { print "FAIL: " $0; bad = 1 } } END { exit bad }' || fail=1
# Its work-precision rows, by the library's benchmarks (gyro::bench), beside dopri5's: one
# repetition of the r4-rolling ladder, each rung timed and measured without an error.
bench=$work/build/gyrobench-tsit5-bench
wp_rows=0
if [ -x "$bench" ]; then
  "$bench" --benchmark_filter='^wp/r4-rolling/(tsit5|dopri5)/' --benchmark_repetitions=1 --benchmark_min_time=0.001 \
    --benchmark_format=json --benchmark_out="$work/wp.json" >/dev/null 2>"$work/wp.err" ||
    { echo "FAIL: gyrobench-tsit5-bench exited $?"; tail -3 "$work/wp.err"; fail=1; }
  wp_rows=$(grep -c '"name": "wp/r4-rolling/tsit5/rtol=' "$work/wp.json")
  dopri=$(grep -c '"name": "wp/r4-rolling/dopri5/rtol=' "$work/wp.json")
  [ "$wp_rows" -ge 4 ] && [ "$wp_rows" = "$dopri" ] || { echo "FAIL: $wp_rows tsit5 wp rows against $dopri of dopri5"; fail=1; }
  ! grep -q '"error_occurred": true' "$work/wp.json" || { echo "FAIL: a wp row reports an error"; fail=1; }
elif grep -q 'gyro::bench' "$work/install/lib"*/cmake/gyrobench/gyrobenchTargets.cmake 2>/dev/null; then
  echo "FAIL: gyro::bench is installed but the example built no gyrobench-tsit5-bench"; fail=1
fi
[ $fail = 0 ] && echo "own solver: $n tsit5 rows pass, $wp_rows wp rows (installed gyrobench, find_package, register_solver, gyro::cli::run, gyro::bench)"
exit $fail
