#!/usr/bin/env bash
# Pair cost of pair_style sdph/ktgf on the paper's case-A bed, side by side with the SPH
# package's sph/taitwater on the same particle positions, and the time-step limit of the
# bed at rest and after settling under gravity.  One MPI rank.
#   bench/ktgf_case_a.sh [lmp-binary]        (STEPS, SETTLE, CONFIGS override the defaults)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
lmp=${1:-$here/../build/lmp}
steps=${STEPS:-500}
settle=${SETTLE:-4000}
# h:kernel pairs: the paper's h = 1.5 dx with both kernels, and 1.2 dx with the B-spline
configs=${CONFIGS:-"0.00855:cubic 0.00855:wendland 0.00684:cubic"}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$here"

pair_time() { awk '/^Pair  *\|/ {print $5; exit}' "$1"; }    # avg Pair time of the 1st run
for config in $configs; do
  h=${config%%:*}
  kernel=${config##*:}
  "$lmp" -in ktgf_case_a_sdph.in -var h "$h" -var kernel "$kernel" -var steps "$steps" -var settle "$settle" \
    -log "$work/sdph.log" -screen none
  "$lmp" -in ktgf_case_a_sph.in -var h "$h" -var steps "$steps" -log "$work/sph.log" -screen none
  atoms=$(awk '/^BENCH sdph/ && /atoms/ {print $8; exit}' "$work/sdph.log")
  t_sdph=$(pair_time "$work/sdph.log")
  t_sph=$(pair_time "$work/sph.log")
  limit0=$(grep -m1 "pair sdph/ktgf: time-step limit" "$work/sdph.log")
  settled=$(grep "settled-limit" "$work/sdph.log" | grep -v print | tail -1)
  limit1=$(grep "pair sdph/ktgf: time-step limit" "$work/sdph.log" | tail -1)
  awk -v h="$h" -v k="$kernel" -v n="$atoms" -v s="$steps" -v a="$t_sdph" -v b="$t_sph" 'BEGIN {
    printf "case-A bed, h = %s m, kernel %s, %d particles, %d steps, 1 rank: pair sdph/ktgf %.3f us/particle-step, pair sph/taitwater %.3f us/particle-step (ratio %.2f)\n",
      h, k, n, s, 1e6 * a / (n * s), 1e6 * b / (n * s), a / b }'
  echo "  at rest (t = 0): ${limit0#pair }"
  echo "  ${settled#BENCH }"
  echo "  settled: ${limit1#pair }"
done
