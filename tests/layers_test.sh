#!/usr/bin/env bash
# The layers depend one way: every project #include "..." is resolved and its layer checked
# against what the including layer may use (docs/extending.md, Layout).  A public header's layer
# is its folder under include/gyrobench/ (include/gyrobench/cases/roitenberg.hpp and
# cases/roitenberg/ are Roitenberg's cases); no include goes through ../.
#   ode               the problem type (headers only)
#   models/           the papers' models and closed forms           -> ode
#   solvers/          the integrators                               -> ode
#   results/          the results schema (data)                     -> ode
#   report/           the report from stored results                -> results
#   verify/           cases as values, the rules, reference solvers -> models, solvers, results
#   cases/roitenberg/ Roitenberg's cases and claims                 -> verify and below
#   cases/merkin/     Merkin's cases and claims                     -> verify and below
#   cases/            the registry of both papers' cases            -> cases/roitenberg, cases/merkin
#   tracks/           voyage logs (NMEA 0183, GPX, CSV) as samples  -> results
#   casefile/         a user's case file                            -> tracks, cases/merkin, verify and below
#   sweeps/           sweeps, Monte Carlo, study, work-precision    -> casefile, cases
#   cli/              the command line                              -> sweeps, report
#   python/           the Python module                             -> sweeps
#   benchmarks/       Google Benchmark                              -> sweeps
#   battery/          the rules' battery                            -> the installed headers of cli and below
#   tests/, fuzz/     may use every layer, private headers too (from the source root)
# The two papers' cases never include each other.  Usage: layers_test.sh SOURCE_DIR.  Exits 1 and
# names each include that crosses a layer, and each folder of more than 20 sources.
set -u
root=$(cd "$1" && pwd)
fail=0
below() {  # below LAYER: the layers LAYER may include, itself among them
  case "$1" in
    ode) echo "ode" ;;
    models|solvers|results) echo "$1 ode" ;;
    report) echo "report results ode" ;;
    verify) echo "verify models solvers results ode" ;;
    cases/roitenberg|cases/merkin) echo "$1 $(below verify)" ;;
    cases) echo "cases cases/roitenberg cases/merkin $(below verify)" ;;
    tracks) echo "tracks results ode" ;;
    casefile) echo "casefile tracks cases/merkin $(below verify)" ;;
    sweeps) echo "sweeps casefile tracks $(below cases)" ;;
    cli) echo "cli report sweeps casefile tracks $(below cases)" ;;
    python) echo "python $(below sweeps)" ;;
    benchmarks) echo "benchmarks $(below sweeps)" ;;
    battery) echo "battery $(below cli)" ;;
    tests|fuzz) echo "tests fuzz $(below cli) benchmarks battery" ;;
  esac
}
allowed() {  # allowed FROM_LAYER TO_LAYER
  local l
  for l in $(below "$1"); do [ "$l" = "$2" ] && return 0; done
  return 1
}
layer_of() {  # layer_of REL_PATH
  local r=$1
  case "$r" in include/gyrobench/*) r=${r#include/gyrobench/} ;; esac
  case "$r" in
    cases/roitenberg*) echo cases/roitenberg ;;
    cases/merkin*) echo cases/merkin ;;
    *) echo "${r%%/*}" ;;
  esac
}
checked=0
while IFS= read -r file; do
  rel=${file#"$root"/}
  from=$(layer_of "$rel")
  [ -n "$(below "$from")" ] || { echo "FAIL: $rel is in no layer ($from): add the layer to layers_test.sh"; fail=1; }
  while IFS= read -r inc; do
    case "$inc" in *../*|../*)
      echo "FAIL: $rel includes \"$inc\" (a ../ include: public headers are \"gyrobench/<layer>/...\")"; fail=1; continue ;;
    esac
    target=$(realpath -m "$(dirname "$file")/$inc")
    [ -e "$target" ] || target=$(realpath -m "$root/include/$inc")  # a public header
    [ -e "$target" ] || target=$(realpath -m "$root/$inc")          # a private one, from tests and fuzz
    [ -e "$target" ] || continue                                    # not a project file
    trel=${target#"$root"/}
    to=$(layer_of "$trel")
    checked=$((checked + 1))
    if ! allowed "$from" "$to"; then
      echo "FAIL: $rel includes $trel ($from may not depend on $to)"
      fail=1
    fi
    # A layer's private header is its own: another layer (tests and fuzz aside) reaches only the
    # installed headers.  The battery is written as a user's own code.
    case "$rel:$trel" in include/*:include/*|*:include/*|tests/*:*|fuzz/*:*) ;; *)
      [ "$from" = "$to" ] || { echo "FAIL: $rel includes $trel, a header private to $to"; fail=1; } ;;
    esac
    # An installed header can only include installed headers.
    case "$rel:$trel" in include/*:include/*) ;; include/*:*)
      echo "FAIL: public header $rel includes $trel, which is not installed"; fail=1 ;;
    esac
  done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$file")
done < <(find "$root/include" "$root/models" "$root/solvers" "$root/results" "$root/report" "$root/verify" \
           "$root/cases" "$root/tracks" "$root/casefile" "$root/sweeps" "$root/cli" "$root/python" "$root/benchmarks" "$root/battery" \
           "$root/tests" "$root/fuzz" \( -name '*.hpp' -o -name '*.cpp' \) | sort)
[ "$checked" -gt 100 ] || { echo "FAIL: only $checked includes checked: the scan is broken"; fail=1; }
# One room per concern, each of a size a reader can hold: no folder of more than 20 sources.
while IFS= read -r dir; do
  n=$(find "$dir" -maxdepth 1 \( -name '*.cpp' -o -name '*.hpp' \) | wc -l)
  [ "$n" -le 20 ] || { echo "FAIL: ${dir#"$root"/} holds $n sources (at most 20: split the concern)"; fail=1; }
done < <(find "$root/include" "$root/models" "$root/solvers" "$root/results" "$root/report" "$root/verify" \
           "$root/cases" "$root/tracks" "$root/casefile" "$root/sweeps" "$root/cli" "$root/python" "$root/benchmarks" "$root/battery" \
           "$root/tests" "$root/fuzz" -type d)
# A claim's verdict comes from the builder of its written rule (verify/claim_ladder.hpp and the
# erratum builder in cases/roitenberg/case_common.hpp), never from a case's own code.
while IFS= read -r hit; do
  echo "FAIL: ${hit#"$root"/} sets a claim's verdict itself (build it with the rule's builder)"; fail=1
done < <(grep -rn --include='*.cpp' --include='*.hpp' -E '\.verdict[[:space:]]*=[^=]' "$root/cases" |
           grep -v '^'"$root"'/cases/roitenberg/case_common.hpp:')
[ $fail = 0 ] && echo "layers: $checked project includes, each within its layer, none through ../"
exit $fail
