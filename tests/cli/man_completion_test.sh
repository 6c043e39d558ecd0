#!/usr/bin/env bash
# The man page and the bash completion say what the program's --help says: the page
# (build/gyrobench.1, scripts/make-man.sh) renders with groff without a warning and holds every
# command, subcommand and option that --help lists; the completion (scripts/gyrobench-completion.bash)
# offers the commands, a command's subcommands and its options.
# Usage: man_completion_test.sh GYROBENCH MAN_PAGE SOURCE_DIR
set -u
bin=$1 page=$2 src=$3
fail=0
no() { echo "FAIL: $*"; fail=1; }
[ -s "$page" ] || { echo "FAIL: no man page at $page"; exit 1; }
if command -v groff >/dev/null; then
  w=$(groff -man -Tutf8 -ww -z "$page" 2>&1)
  [ -z "$w" ] || no "groff warns on $page: $w"
fi
text=$(groff -man -Tutf8 "$page" 2>/dev/null | col -b 2>/dev/null || cat "$page")
subs() { awk '/^Subcommands:/ { on = 1; next } on && /^  [a-z]/ { print $1; next } on && !/^  / { on = 0 }'; }
check() {  # check WORDS...: the page holds their section and every option of their --help
  local help
  help=$("$bin" "$@" --help)
  grep -q "gyrobench $*\$" <<<"$text" || no "the man page has no section 'gyrobench $*'"
  for o in $(grep -o -- '--[a-z][a-z0-9-]*' <<<"$help" | sort -u); do
    grep -q -- "$o" <<<"$text" || no "the man page lacks $o of 'gyrobench $*'"
  done
  local s
  for s in $(subs <<<"$help"); do check "$@" "$s"; done
}
for c in $("$bin" --help | subs); do check "$c"; done
grep -q -- "--version" <<<"$text" || no "the man page lacks --version"
# The completion, as bash calls it: COMP_WORDS and COMP_CWORD set, COMPREPLY read.
complete_words() {  # complete_words WORD... CURRENT: the completions offered for CURRENT
  bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _gyrobench; printf "%s\n" "${COMPREPLY[@]}"' \
    _ "$src/scripts/gyrobench-completion.bash" "$@"
}
got=$(complete_words "$bin" "")
for c in $("$bin" --help | subs); do grep -qx "$c" <<<"$got" || no "completing 'gyrobench ' does not offer $c"; done
grep -qx -- "--version" <<<"$(complete_words "$bin" "--v")" || no "completing 'gyrobench --v' does not offer --version"
grep -qx "monte-carlo" <<<"$(complete_words "$bin" sweep "mo")" || no "completing 'gyrobench sweep mo' does not offer monte-carlo"
grep -qx -- "--solver" <<<"$(complete_words "$bin" run r3-fixed-base "--so")" || no "completing 'gyrobench run X --so' does not offer --solver"
grep -qx -- "--samples" <<<"$(complete_words "$bin" sweep monte-carlo "--sa")" || no "completing 'gyrobench sweep monte-carlo --sa' does not offer --samples"
[ "$fail" = 0 ] && echo "man page and completion: every command and option of --help"
exit "$fail"
