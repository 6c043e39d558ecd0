#!/usr/bin/env bash
# gyrobench as a library (issue #12): install this build into a folder of the build tree,
# build examples/own-solver against the install with find_package(gyrobench), and verify its
# Tsit5 by the rules every built-in solver meets.  Usage: own_solver_test.sh BUILD_DIR
# SOURCE_DIR CXX_COMPILER BUILD_TYPE
set -u
build=$(cd "$1" && pwd); src=$(cd "$2" && pwd); cxx=$3; type=$4
work=$build/own-solver-test
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/install" >"$work/install.log" 2>&1 || { echo "FAIL: install"; tail -5 "$work/install.log"; exit 1; }
cmake -S "$src/examples/own-solver" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/install" \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE="$type" >"$work/configure.log" 2>&1 ||
  { echo "FAIL: configure against the install"; tail -20 "$work/configure.log"; exit 1; }
cmake --build "$work/build" -j2 >"$work/build.log" 2>&1 || { echo "FAIL: build"; grep -m5 -A3 error "$work/build.log"; exit 1; }
bin=$work/build/gyrobench-tsit5
"$bin" list | grep -q '^  tsit5 ' || { echo "FAIL: tsit5 not listed"; exit 1; }
"$bin" verify --solver tsit5 >"$work/verify.txt" 2>/dev/null; rc=$?
rows=$(awk '$2 == "tsit5"' "$work/verify.txt")
n=$(printf '%s\n' "$rows" | grep -c .)
bad=$(printf '%s\n' "$rows" | awk '$4 != "pass"')
fail=0
[ $rc = 0 ] || { echo "FAIL: verify --solver tsit5 exited $rc"; fail=1; }
[ "$n" -ge 20 ] || { echo "FAIL: only $n tsit5 rows"; fail=1; }
[ -z "$bad" ] || { echo "FAIL: tsit5 rows not passing:"; echo "$bad"; fail=1; }
# The tolerance rule of an adaptive solver: the fitted slope of error against rtol >= 0.5.
printf '%s\n' "$rows" | awk '$3 == "tolerance" && $5 == "slope" { if ($6 < 0.5) { print "FAIL: " $0; bad = 1 } } END { exit bad }' || fail=1
[ $fail = 0 ] && echo "own solver: $n tsit5 rows pass (installed gyrobench, find_package, register_solver, gyro::cli::run)"
exit $fail
