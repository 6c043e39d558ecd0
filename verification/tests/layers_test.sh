#!/usr/bin/env bash
# The layers depend one way: every project #include "..." is resolved and its
# layer checked against what the including layer may use.  A public header's layer is its folder
# under include/gyrobench/; no include goes through ../.
#   ode            the problem type (headers only, include/gyrobench/ode) -> ode
#   reference/     the papers (models)         -> reference, ode
#   solvers/       the integrators             -> solvers, ode
#   results/       the results schema (data)   -> results, ode
#   report/        the report from stored results -> report, results, ode
#   verification/  cases, rules, tests         -> verification, results, reference, solvers, ode (tests: + cli, report)
#   cli/           the command line            -> cli, report, verification, results, reference, solvers, ode
#   benchmarks/                                -> benchmarks, verification, results, reference, solvers, ode
#   battery/       the rules' battery          -> battery and the installed headers of cli, verification,
#                                                 results, solvers, ode (what a user's own solver sees)
# Usage: layers_test.sh SOURCE_DIR.  Exits 1 and names each include that crosses a layer.
set -u
root=$(cd "$1" && pwd)
fail=0
allowed() {  # allowed FROM_LAYER TO_LAYER
  case "$1:$2" in
    ode:ode) return 0 ;;
    reference:reference|reference:ode) return 0 ;;
    solvers:solvers|solvers:ode) return 0 ;;
    results:results|results:ode) return 0 ;;
    report:report|report:results|report:ode) return 0 ;;
    verification:verification|verification:results|verification:reference|verification:solvers|verification:ode) return 0 ;;
    verification/tests:cli|verification/tests:report) return 0 ;;
    cli:cli|cli:report|cli:verification|cli:results|cli:reference|cli:solvers|cli:ode) return 0 ;;
    battery:battery|battery:cli|battery:verification|battery:results|battery:solvers|battery:ode) return 0 ;;
    benchmarks:benchmarks|benchmarks:verification|benchmarks:results|benchmarks:reference|benchmarks:solvers|benchmarks:ode) return 0 ;;
  esac
  return 1
}
checked=0
layer_of() {  # layer_of REL_PATH: a public header under include/gyrobench/<layer>/ is of that layer
  case "$1" in include/gyrobench/*) local r=${1#include/gyrobench/}; echo "${r%%/*}" ;; *) echo "${1%%/*}" ;; esac
}
while IFS= read -r file; do
  rel=${file#"$root"/}
  from=$(layer_of "$rel")
  case "$rel" in verification/tests/*|verification/fuzz/*) sub=verification/tests ;; *) sub=$from ;; esac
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
    if ! allowed "$from" "$to" && ! allowed "$sub" "$to"; then
      echo "FAIL: $rel includes $trel ($from may not depend on $to)"
      fail=1
    fi
    # The battery is written as a user's own code: another layer's private header is out of reach.
    case "$rel:$trel" in battery/*:battery/*|battery/*:include/*) ;; battery/*:*)
      echo "FAIL: $rel includes $trel, which is not installed (the battery uses the public API only)"; fail=1 ;;
    esac
    # An installed header can only include installed headers.
    case "$rel:$trel" in include/*:include/*) ;; include/*:*)
      echo "FAIL: public header $rel includes $trel, which is not installed"; fail=1 ;;
    esac
  done < <(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$file")
done < <(find "$root/include" "$root/reference" "$root/solvers" "$root/results" "$root/report" "$root/verification" "$root/cli" "$root/benchmarks" "$root/battery" \
           -name '*.hpp' -o -name '*.cpp' | sort)
[ "$checked" -gt 100 ] || { echo "FAIL: only $checked includes checked: the scan is broken"; fail=1; }
[ $fail = 0 ] && echo "layers: $checked project includes, each within its layer, none through ../"
exit $fail
