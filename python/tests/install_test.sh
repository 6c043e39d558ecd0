#!/usr/bin/env bash
# The module as `cmake --install` puts it, staged under a fresh DESTDIR: under the interpreter's
# own prefix in its site directory (Debian: /usr/lib/python3/dist-packages, where the .deb puts
# it), under another prefix in lib/python3.X/<its site name> (Debian's interpreters read
# /usr/local/lib/python3.X/dist-packages); each beside its stub, importable from there alone (not
# from the build) and working.
# Usage: install_test.sh BUILD_DIR PYTHON SITEARCH (CMake's Python3_SITEARCH: the interpreter's own)
set -euo pipefail
build=$1 python=$2 own_site=$3
own_prefix=$("$python" -c "import sys; print(sys.base_prefix)")
site_name=$(basename "$own_site")
short=$("$python" -c "import sys; print(f'python{sys.version_info[0]}.{sys.version_info[1]}')")
for prefix in /opt/gyro-test "$own_prefix"; do
  stage=$(mktemp -d)
  DESTDIR="$stage" cmake --install "$build" --prefix "$prefix" >/dev/null
  so=$(find "$stage" -name 'gyrobench*.so' | head -1)
  [ -n "$so" ] || { echo "install: no module under $stage$prefix" >&2; exit 1; }
  site=$(dirname "$so")
  if [ "$prefix" = "$own_prefix" ]; then want="$stage$own_site"; else want="$stage$prefix/lib/$short/$site_name"; fi
  [ "$site" = "$want" ] ||
    { echo "install: prefix $prefix put the module in ${site#$stage}, not ${want#$stage}" >&2; exit 1; }
  ls "$site"/gyrobench.pyi >/dev/null
  (cd "$stage" && PYTHONPATH="$site" "$python" - "$site" <<'PY')
import os, sys
import gyrobench
site = sys.argv[1]
assert os.path.dirname(gyrobench.__file__) == site, gyrobench.__file__
err = gyrobench.run("r3-fixed-base", "expm")["errors"]["linf_rel"]
assert err <= 1e-12, err  # verify's bound for the exact propagator
print(f"install: gyrobench imported from {site}; expm on r3-fixed-base rel linf {err:.2e}")
PY
  rm -rf "$stage"
done
