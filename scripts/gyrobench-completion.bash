# bash completion for gyrobench (installed as share/bash-completion/completions/gyrobench).
# The commands and options come from the program's own --help at the time of completion, so
# they are always the ones the installed program takes; after an option that takes a file or a
# folder (and after none), file names.
_gyrobench() {
  local cur=${COMP_WORDS[COMP_CWORD]} bin=${COMP_WORDS[0]}
  local words=() i
  # The command words typed so far (not options, not their values): gyrobench sweep monte-carlo ...
  for ((i = 1; i < COMP_CWORD; i++)); do
    case "${COMP_WORDS[i]}" in -*) break ;; *) words+=("${COMP_WORDS[i]}") ;; esac
  done
  local help
  help=$("$bin" "${words[@]}" --help 2>/dev/null) || return 0
  local subs
  subs=$(awk '/^Subcommands:/ { on = 1; next } on && /^  [a-z]/ { print $1; next } on && !/^  / { on = 0 }' <<<"$help")
  if [[ "$cur" == -* ]]; then
    mapfile -t COMPREPLY < <(compgen -W "$(grep -o -- '--[a-z][a-z0-9-]*' <<<"$help" | sort -u)" -- "$cur")
  elif [ -n "$subs" ] && [ "${#words[@]}" -eq $((COMP_CWORD - 1)) ]; then
    mapfile -t COMPREPLY < <(compgen -W "$subs" -- "$cur")
  else
    mapfile -t COMPREPLY < <(compgen -f -- "$cur")
  fi
}
complete -o filenames -F _gyrobench gyrobench
