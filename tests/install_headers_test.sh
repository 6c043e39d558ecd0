#!/usr/bin/env bash
# Only the public API is installed: the headers cmake/private-headers.txt lists exist, are included
# by no header that is installed and by no example (a program built against an installed
# gyrobench), so leaving them out of the install breaks nothing a user builds.  With INSTALL_DIR
# (the include folder of an install of this source tree), also: the installed headers are exactly
# include/ without the private ones, and no folder is left empty.
# Usage: install_headers_test.sh SOURCE_DIR [INSTALL_DIR].  Exits 1 naming each disagreement.
set -u
root=$1
installed=${2:-}
fail=0
no() { echo "FAIL: $*"; fail=1; }
private=$(sed -n 's/^\(gyrobench\/[^ #]*\).*/\1/p' "$root/cmake/private-headers.txt")
[ -n "$private" ] || no "cmake/private-headers.txt lists no header"
for h in $private; do
  [ -f "$root/include/$h" ] || no "cmake/private-headers.txt lists $h, which include/ does not hold"
done
cd "$root" || exit 1
public=$(find include/gyrobench -name '*.hpp' | sed 's|^include/||' | sort | grep -vxF -f <(printf '%s\n' $private))
for h in $private; do
  pattern="#include [\"<]$h[\">]"
  for p in $public; do
    grep -qE "$pattern" "include/$p" && no "the installed header $p includes the private $h"
  done
  users=$(grep -rlE "$pattern" examples 2>/dev/null)
  [ -z "$users" ] || no "examples include the private $h: $users"
done
if [ -n "$installed" ]; then
  got=$(cd "$installed" && find gyrobench -name '*.hpp' | sort)
  empty=$(cd "$installed" && find gyrobench -type d -empty)
  [ -z "$empty" ] || no "the install holds empty folders: $empty"
  [ "$got" = "$public" ] || no "the installed headers differ from include/ without the private ones: $(diff <(echo "$public") <(echo "$got") | grep '^[<>]' | tr '\n' ' ')"
fi
n_public=$(echo "$public" | wc -l)
n_private=$(echo "$private" | wc -w)
[ "$fail" = 0 ] && echo "install headers: $n_public public, $n_private private, none of these included by a public header or an example"
exit "$fail"
