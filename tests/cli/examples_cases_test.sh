#!/usr/bin/env bash
# Every case file shipped in examples/cases verifies under verify's rules with every solver:
# no check fails (expm, the files' reference, is listed as not applicable).
# Usage: examples_cases_test.sh path/to/gyrobench examples/cases
set -u
bin=$1
dir=$2
fail=0
n=0
for f in "$dir"/*.toml; do
  n=$((n + 1))
  out=$("$bin" verify --case-file "$f" 2>&1)
  rc=$?
  if [ $rc != 0 ]; then
    echo "FAIL: verify --case-file $f exited $rc"
    grep -E "FAIL|gyrobench:" <<<"$out" | head -5
    fail=1
  fi
done
[ $n -ge 4 ] || { echo "FAIL: only $n case files in $dir"; fail=1; }
[ $fail = 0 ] && echo "examples: $n case files verify with every solver"
exit $fail
