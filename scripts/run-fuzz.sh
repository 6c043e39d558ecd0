#!/usr/bin/env bash
# The libFuzzer targets (fuzz/): the argument parsers, the --bench reader, the
# case-file reader and the track readers (CSV, NMEA 0183, GPX), built
# with clang, AddressSanitizer and UBSan, each run for FUZZ_RUNS executions (default 200000;
# FUZZ_RUNS_<target> for one target)
# from its seed corpus (copied to a scratch folder: the committed corpus is not modified).
# Exits non-zero on a crash, a sanitizer report or a violated property; the input is kept in
# BUILD_DIR (default build-fuzz) as crash-*.
set -euo pipefail
cd "$(dirname "$0")/.."
export CXX=clang++
GYRO_EXTRA_PACKAGES="libclang-rt-14-dev" GYRO_WITH_CVODE=OFF bash scripts/install-deps.sh
build_dir=${BUILD_DIR:-build-fuzz}
runs=${FUZZ_RUNS:-200000}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DGYRO_FUZZ=ON -DGYRO_BUILD_TESTS=OFF \
  -DGYRO_BUILD_BENCHMARKS=OFF -DGYRO_WITH_CVODE=OFF >/dev/null
cmake --build "$build_dir" -j"$(nproc)" --target fuzz_args fuzz_bench fuzz_case_file fuzz_track fuzz_nmea fuzz_gpx
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
for t in args bench case_file track nmea gpx; do
  mkdir -p "$scratch/$t"
  cp fuzz/corpus_$t/* "$scratch/$t/"
  # FUZZ_RUNS_<target> (FUZZ_RUNS_args, ..._bench, ..._case_file, ..._track, ..._nmea, ..._gpx) overrides FUZZ_RUNS.
  var="FUZZ_RUNS_$t"
  n=${!var:-$runs}
  echo "fuzz: fuzz_$t, $n executions" >&2
  # A command line is short: 256 bytes.  A benchmark file: 4096.
  len=4096; [ $t = args ] && len=256
  rc=0
  (cd "$build_dir" && "./fuzz/fuzz_$t" -runs="$n" -max_len=$len "$scratch/$t") >"$scratch/$t.log" 2>&1 || rc=$?
  if [ $rc != 0 ]; then tail -40 "$scratch/$t.log" >&2; exit $rc; fi
  grep '^Done' "$scratch/$t.log" >&2
done
