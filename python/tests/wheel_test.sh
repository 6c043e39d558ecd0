#!/usr/bin/env bash
# The module as a Python user installs it: a wheel made from the checkout by `python3 -m build
# --no-isolation --wheel` (setup.py builds CMake's gyro_python, here in the README's build folder,
# already built), installed into a fresh virtual environment (python3 -m venv
# --system-site-packages, for NumPy and pytest) by pip from that file alone, and every Python suite
# (SciPy's where SciPy is) run against it with no PYTHONPATH: the import must come from the
# environment.
# Usage: wheel_test.sh BUILD_DIR PYTHON SOURCE_DIR GYROBENCH
set -euo pipefail
build=$1 python=$2 src=$3 bin=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$python" -c "import build" 2>/dev/null || { echo "wheel: no python3-build for $python (apt-get install python3-build)" >&2; exit 1; }
GYRO_CMAKE_BUILD_DIR="$build" "$python" -m build --no-isolation --wheel --outdir "$work/dist" "$src" >"$work/build.log" 2>&1 ||
  { cat "$work/build.log" >&2; exit 1; }
wheel=$(ls "$work"/dist/gyrobench-*.whl)
"$python" -m venv --system-site-packages "$work/venv"
"$work/venv/bin/pip" install --no-index --no-deps --quiet "$wheel"
cd "$work"
unset PYTHONPATH
"$work/venv/bin/python" - "$work/venv" <<'PY'
import sys
import gyrobench
assert gyrobench.__file__.startswith(sys.argv[1]), gyrobench.__file__
print(f"wheel: gyrobench {gyrobench.__version__} imported from {gyrobench.__file__}")
PY
suites=("$src"/python/tests/test_*.py)
"$work/venv/bin/python" -c "import scipy" 2>/dev/null || suites=("${suites[@]/*test_score_scipy.py/}")
PYTHONDONTWRITEBYTECODE=1 GYRO_BIN="$bin" GYRO_SOURCE_DIR="$src" \
  "$work/venv/bin/python" -m pytest -q -p no:cacheprovider ${suites[@]}
