#!/usr/bin/env bash
# The sweeps give the same bytes at any scale: the same sweep on 1 rank (no launcher), under
# mpirun -np 2 and -np 4 (oversubscribed on this machine's cores), with 1 and 2 threads per rank:
# summary.json byte for byte, and the shards' sample lines as a set (each rank writes its own
# shard, in the order its blocks finish).  Then a sweep killed under mpirun -np 2 resumes on 4
# ranks to the same bytes.
# Every kind: the Monte Carlo, the ballistic grid, and a design sweep on drawn manoeuvres.
# Usage: mpi_sweep_test.sh GYROBENCH MPIEXEC   (exit 77, ctest's skip, when built without MPI)
set -uo pipefail
bin=$1 mpiexec=${2:-}
if [ -z "$mpiexec" ] || [ "$mpiexec" = "GYRO_MPIEXEC-NOTFOUND" ] || [ "$mpiexec" = none ]; then
  echo "SKIP: this gyrobench is built without MPI (GYRO_WITH_MPI=OFF, or libopenmpi-dev not installed)"
  exit 77
fi
# Open MPI refuses to run as root without these; this is the test's business, not the README's.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# ASan builds: what Open MPI keeps at exit is not gyrobench's leak.  The suppressions name its
# libraries, so LeakSanitizer needs whole stacks through them (Open MPI is built without frame
# pointers: fast_unwind_on_malloc=0) and its components still loaded at exit (no dlclose).
export LSAN_OPTIONS="suppressions=$(dirname "$0")/lsan-openmpi.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
# LeakSanitizer's tracer can take a dynamic TLS block (Open MPI's dlopen'ed components) for a
# glibc 2.19 header and scan an address range that does not exist (google/sanitizers#1322): at
# exit it crashes ("Tracer caught signal 11", a DTLS range from 0x4a1c) in the ranks of
# r6-schuler's Monte Carlo on 4 ranks, depending on the address layout.  So dynamic TLS is not
# intercepted (intercept_tls_get_addr=0): LeakSanitizer still scans the stacks, the static TLS
# (gyrobench's libraries are loaded at start, so theirs is static), the globals and the heap.
export ASAN_OPTIONS="fast_unwind_on_malloc=0:intercept_tls_get_addr=0${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export OMPI_MCA_mca_base_component_disable_dlclose=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
run() {  # run NAME RANKS THREADS -- sweep args...
  local name=$1 ranks=$2 threads=$3; shift 4
  local launch=()
  [ "$ranks" = 0 ] || launch=("$mpiexec" -np "$ranks" --oversubscribe)
  if ! "${launch[@]}" "$bin" sweep "$@" --threads "$threads" --out "$work/$name" >"$work/$name.out" 2>"$work/$name.err"; then
    echo "FAIL: ${launch[*]} gyrobench sweep $* --threads $threads: $(tail -3 "$work/$name.err")"
    fail=1
  fi
}
same() {  # same A B: summary bytes and sample sets
  cmp -s "$work/$1/summary.json" "$work/$2/summary.json" || { echo "FAIL: summary.json of $2 differs from $1's"; fail=1; }
  cmp -s <(cat "$work/$1"/samples-*.jsonl | sort) <(cat "$work/$2"/samples-*.jsonl | sort) ||
    { echo "FAIL: the samples of $2 differ from $1's"; fail=1; }
}
wait_blocks() {  # wait_blocks DIR N: until N block records are in DIR (at most 30 s)
  for _ in $(seq 1 600); do
    [ "$(cat "$1"/blocks-*.jsonl 2>/dev/null | wc -l)" -ge "$2" ] && return
    sleep 0.05
  done
}
cases=$(dirname "$0")/../../examples/cases
for kind in mc grid design; do
  case $kind in
    mc) args=(monte-carlo --case r6-schuler --samples 600 --block 7) ;;
    grid) args=(ballistic-grid --points 400 --block 9) ;;
    # The design sweep on drawn manoeuvres (its report folder too: rank 0 writes it).
    design) args=(case --case-file "$cases/random-turns.toml" --vary s=0.004:0.02:3 --vary k=0.01:0.03:2 --samples 20 --block 3) ;;
  esac
  run "$kind-solo-1" 0 1 -- "${args[@]}"
  for ranks in 1 2 4; do
    for threads in 1 2; do
      run "$kind-np$ranks-t$threads" "$ranks" "$threads" -- "${args[@]}"
      same "$kind-solo-1" "$kind-np$ranks-t$threads"
    done
  done
  # Every rank wrote its own shard.
  [ "$(ls "$work/$kind-np4-t1"/samples-*.jsonl | wc -l)" = 4 ] || { echo "FAIL: $kind on 4 ranks: not 4 shards"; fail=1; }
done
grep -q "on 4 ranks x 2 threads" "$work/mc-np4-t2.out" || { echo "FAIL: the sweep does not say its ranks: $(cat "$work/mc-np4-t2.out")"; fail=1; }
# Killed under mpirun -np 2, resumed on 4 ranks.
args=(monte-carlo --case r6-schuler --samples 20000 --block 100)
"$mpiexec" -np 2 "$bin" sweep "${args[@]}" --threads 1 --out "$work/k" >/dev/null 2>&1 &
pid=$!
wait_blocks "$work/k" 10
kill -9 $pid 2>/dev/null; pkill -9 -f "$work/k" 2>/dev/null; wait $pid 2>/dev/null
[ -e "$work/k/summary.json" ] && { echo "FAIL: the sweep finished before the kill (no kill tested)"; fail=1; }
run k 4 1 -- "${args[@]}" --resume
grep -q "blocks done before, resumed" "$work/k.out" || { echo "FAIL: --resume did not resume: $(cat "$work/k.out")"; fail=1; }
run k0 0 2 -- "${args[@]}"
same k0 k
# A SIGKILLed mpirun can leave its ranks running (Open MPI gives them process groups of their own):
# a resume beside them is refused while any of them holds the folder, and once they are gone it
# completes the set, each sample once.
"$mpiexec" -np 2 "$bin" sweep "${args[@]}" --threads 1 --out "$work/o" >/dev/null 2>&1 &
pid=$!
wait_blocks "$work/o" 10
kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
refused=0
for _ in $(seq 1 240); do  # a hang guard of about two minutes while the left ranks run
  if "$bin" sweep "${args[@]}" --threads 2 --out "$work/o" --resume >"$work/o.out" 2>"$work/o.err"; then break; fi
  if ! grep -q "in use by another gyrobench sweep\|ranks of an earlier run still write" "$work/o.err"; then
    echo "FAIL: a resume beside a killed mpirun's ranks: $(cat "$work/o.err")"; fail=1; break
  fi
  refused=$((refused + 1))
  sleep 0.5
done
same k0 o
echo "mpi sweeps: a resume beside a killed mpirun's ranks was refused $refused time(s), then completed the set"
[ $fail = 0 ] && echo "mpi sweeps: identical bytes on 1, 2 and 4 ranks x 1 and 2 threads; resumed from 2 ranks on 4"
exit $fail
