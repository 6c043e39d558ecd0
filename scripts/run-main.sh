#!/usr/bin/env bash
# The main job: build; run every case through every solver and every claim, printing the
# verification table; write the report to reports/ (kept intact if anything fails).
# Exits 1 if a verification check failed (the report is written all the same).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build_dir=${BUILD_DIR:-build}
rc=0
"$build_dir"/gyrobench verify --json "$build_dir"/verify.json || rc=$?
[ "$rc" -le 1 ] || exit "$rc"
"$build_dir"/gyrobench report --out reports
exit "$rc"
