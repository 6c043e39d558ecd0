#!/usr/bin/env bash
# Parallel efficiency of `gyrobench sweep monte-carlo` on this machine's two cores, measured in one
# run (this machine is shared and its two cores differ from run to run, so each is timed alone,
# pinned, beside the parallel runs, round after round):
#   T0, T1   N samples on core 0 alone, on core 1 alone (taskset, --threads 1)
#   Tmpi     2N samples on 2 ranks (mpirun -np 2 --bind-to core, --threads 1)
#   Tthr     2N samples on 2 threads of one process (taskset -c 0,1, --threads 2)
# Each time is the sweep's own ("in S s" of its output: the samples, the reduction and the
# writes, not the program's start or MPI's); the launcher's cost, mpirun's start and finish, is
# the wall time less that, printed beside.  The ideal time for 2N samples on the two cores is
# 2 T0 T1 / (T0 + T1) (each core at its own rate); efficiency = ideal / measured.
# Usage: benchmarks/sweep_scaling.sh [GYROBENCH] [N] [ROUNDS]
set -euo pipefail
bin=${1:-build/gyrobench} n=${2:-50000} rounds=${3:-5}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
command -v mpirun >/dev/null || { echo "sweep_scaling: mpirun not found (Debian openmpi-bin)" >&2; exit 1; }
args=(sweep monte-carlo --case r6-schuler)
# The sweep's own seconds, then the wall seconds.
secs() {
  local t0 t1 out
  t0=$(date +%s.%N)
  out=$("$@")
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" -v line="$(grep -o 'in [0-9.e+-]* s' <<<"$out" | head -1)" \
    'BEGIN { split(line, w, " "); print w[2], b - a }'
}
echo "round T0_s T1_s Tmpi_s Tthr_s eff_mpi eff_threads mpirun_overhead_s"
for r in $(seq 1 "$rounds"); do
  read -r t0 _ < <(secs taskset -c 0 "$bin" "${args[@]}" --samples "$n" --threads 1)
  read -r t1 _ < <(secs taskset -c 1 "$bin" "${args[@]}" --samples "$n" --threads 1)
  read -r tm wm < <(secs mpirun -np 2 --bind-to core "$bin" "${args[@]}" --samples $((2 * n)) --threads 1)
  read -r tt _ < <(secs taskset -c 0,1 "$bin" "${args[@]}" --samples $((2 * n)) --threads 2)
  awk -v r="$r" -v a="$t0" -v b="$t1" -v m="$tm" -v t="$tt" -v w="$wm" 'BEGIN {
    ideal = 2 * a * b / (a + b)
    printf "%d %.3f %.3f %.3f %.3f %.3f %.3f %.3f\n", r, a, b, m, t, ideal / m, ideal / t, w - m }'
done | awk '{ print; fflush(); n++; for (c = 2; c <= 8; c++) v[c, n] = $c }
  END {
    split("T0_s T1_s Tmpi_s Tthr_s eff_mpi eff_threads mpirun_overhead_s", name, " ")
    for (c = 2; c <= 8; c++) {
      s = 0; q = 0
      for (i = 1; i <= n; i++) { a[i] = v[c, i]; s += a[i]; q += a[i] * a[i] }
      for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
      m = s / n; var = q / n - m * m
      med = (n % 2) ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2
      cv = (m > 0 && var > 0) ? sqrt(var) / m : 0
      printf "median %-18s %.3f  cv %.3f\n", name[c - 1], med, cv
    }
  }'
