#!/usr/bin/env bash
# The Debian package as a user installs it: `cpack -G DEB` in the build folder makes
# gyrobench_<version>_amd64.deb, `apt-get install ./...deb` installs it into the system, and then
# the installed program verifies Roitenberg's fixed-base cases, the installed Python module is
# imported by Debian's python3 from /usr/lib/python3/dist-packages, the man page and the
# completion are where man and bash look, and the own-solver example builds against the
# installed CMake package (find_package(gyrobench)) and runs; the package is removed again.
# Skipped (exit 77, with the reason) where it cannot install into the system: not root, no
# apt-get, or a gyrobench package already installed (a user's, not to be replaced).
# Usage: package_deb_test.sh BUILD_DIR SOURCE_DIR
set -u
build=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
[ "$(id -u)" = 0 ] || { echo "SKIP: installing a .deb needs root"; exit 77; }
command -v apt-get >/dev/null && command -v dpkg >/dev/null || { echo "SKIP: no apt-get and dpkg"; exit 77; }
if dpkg -s gyrobench >/dev/null 2>&1; then echo "SKIP: a gyrobench package is installed already"; exit 77; fi
work=$(mktemp -d)
installed=0
cleanup() {
  [ "$installed" = 1 ] && DEBIAN_FRONTEND=noninteractive apt-get remove -y -qq gyrobench >/dev/null 2>&1
  rm -rf "$work"
}
trap cleanup EXIT
fail=0
no() { echo "FAIL: $*"; fail=1; }
version=$(sed -n 's/^project(gyrobench VERSION \([0-9.]*\) .*/\1/p' "$src/CMakeLists.txt")
(cd "$build" && cpack -G DEB -B "$work/cpack") >"$work/cpack.log" 2>&1 || { tail -5 "$work/cpack.log"; no "cpack"; exit 1; }
deb=$work/cpack/gyrobench_${version}_amd64.deb
[ -f "$deb" ] || { ls "$work/cpack"; no "no $deb"; exit 1; }
depends=$(dpkg-deb -f "$deb" Depends)
for lib in libfmt libstdc++6 python3-numpy; do grep -q "$lib" <<<"$depends" || no "Depends lacks $lib: $depends"; done
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$deb" >"$work/apt.log" 2>&1 ||
  { tail -5 "$work/apt.log"; no "apt-get install $deb"; exit 1; }
installed=1
[ "$(command -v gyrobench)" = /usr/bin/gyrobench ] || no "gyrobench is not /usr/bin/gyrobench"
[ "$(/usr/bin/gyrobench --version | head -1)" = "gyrobench $version" ] || no "the installed --version is not $version"
(cd / && /usr/bin/gyrobench verify --case 'r3-*' >"$work/verify.txt" 2>&1) || { tail -3 "$work/verify.txt"; no "installed verify --case 'r3-*'"; }
(cd / && env -u PYTHONPATH /usr/bin/python3 -c "
import gyrobench
assert gyrobench.__file__.startswith('/usr/lib/python3/dist-packages/'), gyrobench.__file__
assert gyrobench.__version__ == '$version'
assert gyrobench.run('r3-fixed-base', 'expm')['errors']['linf_rel'] <= 1e-12
") || no "the installed Python module"
[ -f /usr/share/man/man1/gyrobench.1 ] || no "no /usr/share/man/man1/gyrobench.1"
[ -f /usr/share/bash-completion/completions/gyrobench ] || no "no bash completion"
cmake -S "$src/examples/own-solver" -B "$work/own" -DCMAKE_BUILD_TYPE=Release >"$work/own.log" 2>&1 &&
  cmake --build "$work/own" -j2 >>"$work/own.log" 2>&1 || { tail -10 "$work/own.log"; no "the own-solver example against the package"; }
if [ -x "$work/own/gyrobench-tsit5" ]; then
  "$work/own/gyrobench-tsit5" list | grep -q '^  tsit5 ' || no "the example's program does not list tsit5"
  "$work/own/gyrobench-tsit5" verify --case r3-fixed-base --solver tsit5 >"$work/tsit5.txt" 2>&1 ||
    { tail -3 "$work/tsit5.txt"; no "the example's verify"; }
fi
grep -q "/usr/lib/cmake/gyrobench" "$work/own/CMakeCache.txt" || no "the example did not find the package's CMake files"
DEBIAN_FRONTEND=noninteractive apt-get remove -y -qq gyrobench >/dev/null 2>&1 || no "apt-get remove gyrobench"
installed=0
[ ! -e /usr/bin/gyrobench ] || no "/usr/bin/gyrobench is still there after the removal"
[ "$fail" = 0 ] && echo "deb: $(basename "$deb") installed, used (verify, python3, own solver) and removed"
exit "$fail"
