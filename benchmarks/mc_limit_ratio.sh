#!/usr/bin/env bash
# One Monte Carlo sample of r6-schuler (mc/sample) against its own limit
# (mc/limit: the sample's matrix exponentials alone plus the bare x <- Φ x + c loop over its
# outputs), as a ratio measured inside each round: both benchmarks in one process, their
# repetitions randomly interleaved (so a slow spell of this shared machine falls on both), the
# ratio of the two medians per round, and over the rounds the ratio's median and coefficient of
# variation.  Pinned to one core (taskset -c CORE).
# Usage: benchmarks/mc_limit_ratio.sh [GYRO_BENCHMARKS] [ROUNDS] [CORE]
set -euo pipefail
bin=${1:-build/benchmarks/gyro_benchmarks} rounds=${2:-11} core=${3:-0}
[ -x "$bin" ] || { echo "mc_limit_ratio: $bin is not an executable (build the benchmarks first)" >&2; exit 1; }
echo "round sample_us limit_us ratio"
rows=$(for r in $(seq 1 "$rounds"); do
  taskset -c "$core" "$bin" --benchmark_filter='^mc/' --benchmark_enable_random_interleaving=true \
    --benchmark_report_aggregates_only=true --benchmark_format=csv 2>/dev/null |
    awk -F, -v r="$r" '
      # s_per_sample is the last user counter; Google Benchmark writes seconds.
      NR == 1 { for (i = 1; i <= NF; i++) if ($i == "\"s_per_sample\"" || $i == "s_per_sample") col = i; next }
      $1 ~ /mc\/sample.*_median/ { s = $col * 1e6 }
      $1 ~ /mc\/limit.*_median/ { l = $col * 1e6 }
      END { if (!(s > 0 && l > 0)) exit 1; printf "%d %.2f %.2f %.4f\n", r, s, l, s / l }'
done)
echo "$rows"
awk '{ x[++n] = $4; sum += $4; sq += $4 * $4 }
  END {
    if (n == 0) exit 1
    for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (x[j] < x[i]) { t = x[i]; x[i] = x[j]; x[j] = t }
    med = (n % 2) ? x[(n + 1) / 2] : (x[n / 2] + x[n / 2 + 1]) / 2
    mean = sum / n; sd = sqrt((sq / n - mean * mean) > 0 ? sq / n - mean * mean : 0)
    printf "mc/sample over mc/limit: median %.3f, cv %.3f, range %.3f-%.3f over %d rounds (P6 asks <= 1.3)\n",
      med, sd / mean, x[1], x[n], n
  }' <<<"$rows"
