#!/usr/bin/env bash
# Pair cost of pair_style sdph/ktgf on the paper's case-A bed, side by side with the SPH
# package's sph/taitwater on the same particle positions, and the time-step limit of the
# bed at rest and after settling under gravity.  One MPI rank.
#   bench/ktgf_case_a.sh [lmp-binary [baseline-lmp-binary]]
#   (STEPS, SETTLE, CONFIGS, REPEATS override the defaults)
# A repeat runs sdph/ktgf (then the baseline binary's, if given) and sph/taitwater back to
# back; the cost is the CPU time of LAMMPS's Pair section (timer full: its time x its %CPU),
# so that the waits of a shared machine are not counted, and a ratio is that of one
# repeat's runs.  Per configuration: one line per repeat, then the median and the range
# over the repeats.  The settling (SETTLE steps) runs in the first repeat only.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
lmp=${1:-$here/../build/lmp}
base=${2:-}
steps=${STEPS:-500}
settle=${SETTLE:-4000}
repeats=${REPEATS:-3}
# h:kernel pairs: the paper's h = 1.5 dx with both kernels, and 1.2 dx with the B-spline
configs=${CONFIGS:-"0.00855:cubic 0.00855:wendland 0.00684:cubic"}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$here"

pair_cpu() { awk '/^Pair  *\|/ {print $5 * $11 / 100; exit}' "$1"; }    # of the 1st run
atoms_of() { awk '/^BENCH/ && /atoms/ {for (i = 1; i < NF; i++) if ($i == "atoms") print $(i + 1); exit}' "$1"; }
per_step() { awk -v t="$1" -v n="$2" -v s="$steps" 'BEGIN {printf "%.3f", 1e6 * t / (n * s)}'; }
# "median M (range LO-HI)" of the numbers on stdin
median_range() {
  sort -g | awk '{v[NR] = $1} END {m = NR % 2 ? v[(NR + 1) / 2] : 0.5 * (v[NR / 2] + v[NR / 2 + 1]);
    printf "median %.3f (range %.3f-%.3f)", m, v[1], v[NR]}'
}

for config in $configs; do
  h=${config%%:*}
  kernel=${config##*:}
  : >"$work/ratios"
  : >"$work/base_ratios"
  for repeat in $(seq "$repeats"); do
    s=$settle
    [ "$repeat" -gt 1 ] && s=0
    "$lmp" -in ktgf_case_a_sdph.in -var h "$h" -var kernel "$kernel" -var steps "$steps" -var settle "$s" \
      -log "$work/sdph.log" -screen none
    if [ -n "$base" ]; then
      "$base" -in ktgf_case_a_sdph.in -var h "$h" -var kernel "$kernel" -var steps "$steps" -var settle 0 \
        -log "$work/base.log" -screen none
    fi
    "$lmp" -in ktgf_case_a_sph.in -var h "$h" -var steps "$steps" -log "$work/sph.log" -screen none
    atoms=$(atoms_of "$work/sdph.log")
    t_sdph=$(pair_cpu "$work/sdph.log")
    t_sph=$(pair_cpu "$work/sph.log")
    ratio=$(awk -v a="$t_sdph" -v b="$t_sph" 'BEGIN {printf "%.2f", a / b}')
    echo "$ratio" >>"$work/ratios"
    line="case-A bed, h = $h m, kernel $kernel, $atoms particles, $steps steps, 1 rank, repeat $repeat: pair sdph/ktgf $(per_step "$t_sdph" "$atoms") us/particle-step, pair sph/taitwater $(per_step "$t_sph" "$atoms") us/particle-step (ratio $ratio)"
    if [ -n "$base" ]; then
      t_base=$(pair_cpu "$work/base.log")
      base_ratio=$(awk -v a="$t_base" -v b="$t_sph" 'BEGIN {printf "%.2f", a / b}')
      echo "$base_ratio" >>"$work/base_ratios"
      line="$line; baseline $(per_step "$t_base" "$atoms") us/particle-step (ratio $base_ratio)"
    fi
    echo "$line"
    if [ "$repeat" -eq 1 ]; then
      limit0=$(grep -m1 "pair sdph/ktgf: time-step limit" "$work/sdph.log")
      settled=$(grep "settled-limit" "$work/sdph.log" | grep -v print | tail -1)
      limit1=$(grep "pair sdph/ktgf: time-step limit" "$work/sdph.log" | tail -1)
    fi
  done
  summary="  h = $h m, kernel $kernel, $repeats interleaved repeats: ratio sdph/ktgf : sph/taitwater $(median_range <"$work/ratios")"
  [ -n "$base" ] && summary="$summary; baseline $(median_range <"$work/base_ratios")"
  echo "$summary"
  echo "  at rest (t = 0): ${limit0#pair }"
  echo "  ${settled#BENCH }"
  echo "  settled: ${limit1#pair }"
done
