#!/usr/bin/env bash
# The module's thread suite (test_threads.py) under ThreadSanitizer: a build configured with
# -DGYRO_TSAN=ON makes a module instrumented for it, and Debian's python3, which is not, loads it
# with the runtime preloaded (the GIL's mutexes are then seen, Python's own accesses are not).
# A race stops the run with TSan's exit code 66.  pytest's capture is off (-s) so that the
# report reaches stderr.  Usage: tsan_threads.sh BUILD_DIR GYROBENCH_BINARY
set -euo pipefail
build_dir=$1
here=$(cd "$(dirname "$0")" && pwd)
runtime=$(gcc -print-file-name=libtsan.so)
if [ ! -e "$runtime" ]; then
  echo "tsan_threads.sh: no ThreadSanitizer runtime at $runtime (apt-get install libgcc-12-dev)" >&2
  exit 1
fi
LD_PRELOAD="$runtime" TSAN_OPTIONS="halt_on_error=1 ${TSAN_OPTIONS:-}" PYTHONPATH="$build_dir/python" \
  PYTHONDONTWRITEBYTECODE=1 GYRO_BIN="$2" GYRO_SOURCE_DIR="$(cd "$here/../.." && pwd)" \
  /usr/bin/python3 -m pytest -q -s -p no:cacheprovider "$here/test_threads.py"
