#!/usr/bin/env bash
# The tests: build, then every GoogleTest suite and the command-line checks under ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh "$@"
build_dir=${BUILD_DIR:-build}
ctest --test-dir "$build_dir" -j"$(nproc)" --output-on-failure
