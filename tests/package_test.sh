#!/usr/bin/env bash
# What a person adopting gyrobench reads first agrees with the build: a LICENSE, a NOTICE naming
# the license of every library scripts/install-deps.sh installs to link against, a CITATION.cff
# with CMake's project version and both papers as references, and the README naming the license.
# Usage: package_test.sh SOURCE_DIR.  Exits 1 naming each disagreement.
set -u
root=$1
fail=0
no() { echo "FAIL: $*"; fail=1; }
[ -s "$root/LICENSE" ] && grep -q "^MIT License" "$root/LICENSE" || no "LICENSE is missing or not the MIT License"
version=$(sed -n 's/^project(gyrobench VERSION \([0-9.]*\) .*/\1/p' "$root/CMakeLists.txt")
[ -n "$version" ] || no "CMakeLists.txt has no project(gyrobench VERSION ...)"
# Every -dev package the build links or includes is in NOTICE with its license.
for p in libeigen3-dev libboost-dev libsundials-dev libcli11-dev libfmt-dev nlohmann-json3-dev libtomlplusplus-dev \
  libgeographiclib-dev libpugixml-dev libbenchmark-dev libgtest-dev pybind11-dev libopenmpi-dev; do
  grep -q -- "$p" "$root/scripts/install-deps.sh" || no "$p is not installed by scripts/install-deps.sh (update this list)"
  grep -qE -- " $p +[A-Z]" "$root/NOTICE" || no "NOTICE does not name $p and its license"
done
# And no package installs that NOTICE leaves out (a new dependency needs its line).
for p in $(grep -o 'lib[a-z0-9+-]*-dev\|[a-z0-9]*-json3-dev\|pybind11-dev' "$root/scripts/install-deps.sh" | sort -u); do
  case "$p" in python3-dev|libclang-rt-*) continue ;; esac
  grep -q -- " $p " "$root/NOTICE" || no "scripts/install-deps.sh installs $p, which NOTICE does not name"
done
# CITATION.cff by its lines (no YAML library is a dependency): the keys a reader needs, both papers.
c="$root/CITATION.cff"
for k in '^cff-version: 1.2.0$' '^type: software$' '^license: MIT$' '^title: ' '^authors:' '^references:' \
  '^    year: 1943$' '^    year: 1963$'; do
  grep -q -- "$k" "$c" || no "CITATION.cff has no line matching $k"
done
cff=$(sed -n 's/^version: "\(.*\)"$/\1/p' "$c")
[ "$cff" = "$version" ] || no "CITATION.cff's version is '$cff', CMake's is '$version'"
grep -q "MIT License" "$root/README.md" || no "README.md does not name the license"
[ "$fail" = 0 ] && echo "package: LICENSE, NOTICE, CITATION.cff (version $version) and README agree"
exit "$fail"
