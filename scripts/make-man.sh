#!/usr/bin/env bash
# The man page gyrobench.1, from the program's own --help of every command and subcommand (and
# --version for its header): the page says what --help says, and is regenerated with the
# program (the gyro_man target).  Usage: make-man.sh GYROBENCH OUT
set -euo pipefail
bin=$1 out=$2
# roff-safe text: backslashes escaped, a line starting with . or ' made literal.
esc() { sed -e 's/\\/\\e/g' -e "s/^\([.']\)/\\\\\&\1/"; }
# The subcommands a help text lists (the words at two spaces' indent under "Subcommands:").
subcommands() { awk '/^Subcommands:/ { on = 1; next } on && /^  [a-z]/ { print $1; next } on && !/^  / { on = 0 }'; }
version=$("$bin" --version | head -1)
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
{
  echo ".TH GYROBENCH 1 \"\" \"${version}\" \"User Commands\""
  echo ".SH NAME"
  echo "gyrobench \\- verify and benchmark ODE integrators on the theory of gyroscopic verticals"
  echo ".SH SYNOPSIS"
  echo ".B gyrobench"
  echo ".I command"
  echo "[options]"
  echo ".SH DESCRIPTION"
  echo ".nf"
  "$bin" --help | esc
  echo ".fi"
  walk() {  # walk WORDS...: the help of `gyrobench WORDS`, then of each of its subcommands
    local help
    help=$("$bin" "$@" --help)
    echo ".SS gyrobench $*"
    echo ".nf"
    esc <<<"$help"
    echo ".fi"
    local s
    for s in $(subcommands <<<"$help"); do walk "$@" "$s"; done
  }
  echo ".SH COMMANDS"
  for c in $("$bin" --help | subcommands); do walk "$c"; done
  echo ".SH VERSION"
  echo ".nf"
  "$bin" --version | esc
  echo ".fi"
  echo ".SH SEE ALSO"
  echo "The documents in docs/ of the source (command-line.md is the commands' reference)."
} >"$tmp"
chmod 644 "$tmp"
mv "$tmp" "$out"
trap - EXIT
