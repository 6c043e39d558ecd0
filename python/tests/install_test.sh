#!/usr/bin/env bash
# The module as `cmake --install` puts it: into GYRO_PYTHON_INSTALL_DIR (under the prefix when
# relative), staged under a fresh DESTDIR, beside its stub, importable from there alone (not from
# the build) and working.
# Usage: install_test.sh BUILD_DIR PYTHON INSTALL_PREFIX GYRO_PYTHON_INSTALL_DIR
set -euo pipefail
build=$1 python=$2 install_prefix=$3 dir=$4
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
DESTDIR="$stage" cmake --install "$build" >/dev/null
case "$dir" in /*) site="$stage$dir" ;; *) site="$stage$install_prefix/$dir" ;; esac
ls "$site"/gyrobench*.so "$site"/gyrobench.pyi >/dev/null
cd "$stage"
PYTHONPATH="$site" "$python" - "$site" <<'PY'
import os, sys
import gyrobench
site = sys.argv[1]
assert os.path.dirname(gyrobench.__file__) == site, gyrobench.__file__
err = gyrobench.run("r3-fixed-base", "expm")["errors"]["linf_rel"]
assert err <= 1e-12, err  # verify's bound for the exact propagator
print(f"install: gyrobench imported from {site}; expm on r3-fixed-base rel linf {err:.2e}")
PY
