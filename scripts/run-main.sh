#!/usr/bin/env bash
# The main job: build, then run every case through every solver and print the verification
# table (exit 1 if any check fails).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build_dir=${BUILD_DIR:-build}
"$build_dir"/gyrobench verify --json "$build_dir"/verify.json
