#!/usr/bin/env bash
# 1 -> 2 ranks speed-up of the reference scene (issue 15): examples/bubble-orifice/bed.in
# (res 1, case A, 10 m/s, 0.05 s of settling and 0.30 s after the jump, the fast settings of
# bench/speed_vs_baseline.sh) run with one binary on 1 rank and on 2 ranks alternately, PAIRS
# times (1 rank first, then 2 ranks, right after it), so that each pair sees the same machine.
# Prints per pair the wall times (mpirun's start included) and the loop times of the two runs
# and their ratios, and the ratio of the Pair sections (each rank's own pair work, no message
# inside: on an otherwise idle 2-core machine about 2, lower when another job takes a core's
# share), then the medians with their range.  CEILING=1 also runs, in each pair, two 1-rank
# copies at once: a code that halved its work perfectly on 2 ranks would take half the
# slower copy's time, so 2 x (1 rank alone) / (slower copy) is the most this machine allows
# at that moment ("ceiling"), and the 2-rank ratio over it is the code's share.  The ceiling
# compares runs a minute apart, so it has the machine's drift in it (above 2: the machine got
# faster in between); quote its median.
#
#   bench/ranks_speedup.sh
#
# Environment: PAIRS (default 5), VARS (as in speed_vs_baseline.sh), LMP (default
# build/lmp), OUT (folder of the runs, default a new ${TMPDIR:-/tmp}/sdph_ranks.XXXX),
# MPI_OPTIONS (more mpirun options, e.g. "--bind-to none"; Open MPI binds 2 ranks to cores),
# CEILING (1: the two copies at once in each pair, above; default 0).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
PAIRS=${PAIRS:-5}
VARS=${VARS:--var dtadapt 0.7 -var gasevery 4 -var thermo 80}
LMP=$(realpath "${LMP:-$here/build/lmp}")
OUT=${OUT:-$(mktemp -d "${TMPDIR:-/tmp}/sdph_ranks.XXXX")}
mkdir -p "$OUT"
mpi=(mpirun -np 2 --oversubscribe)
[ "$(id -u)" = 0 ] && mpi+=(--allow-run-as-root)
# shellcheck disable=SC2206
mpi+=(${MPI_OPTIONS:-})

run() { # ranks pair [name]: one run in OUT/name.K (default npN); prints "wall loop pair" (s)
  local np=$1 k=$2 dir launch=() start end
  dir=$OUT/${3:-np$np}.$k
  rm -rf "$dir" && mkdir -p "$dir"
  cp "$here/examples/bubble-orifice/bed.in" "$dir/"
  [ "$np" -gt 1 ] && launch=("${mpi[@]}")
  start=$(date +%s.%N)
  # shellcheck disable=SC2086
  (cd "$dir" && "${launch[@]}" "$LMP" -in bed.in -var pot "$here/potentials" $VARS \
     -log log.lammps -screen none) || {
    echo "FAILED: $np rank(s), $dir/log.lammps:" >&2
    tail -5 "$dir/log.lammps" >&2
    return 1
  }
  end=$(date +%s.%N)
  # the loop times and the Pair sections' averages over the ranks of the input's runs
  # (settling and jet), summed
  awk -v a="$start" -v b="$end" '/^Loop time of/ { loop += $4 } /^Pair  *\|/ { pair += $5 }
    END { printf "%.3f %.3f %.3f\n", b - a, loop, pair }' "$dir/log.lammps"
}

walls=() loops=() pairs=() ceilings=() shares=()
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }
for k in $(seq 1 "$PAIRS"); do
  read -r w1 l1 p1 < <(run 1 "$k")
  read -r w2 l2 p2 < <(run 2 "$k")
  rw=$(ratio "$w1" "$w2") rl=$(ratio "$l1" "$l2") rp=$(ratio "$p1" "$p2")
  echo "bubble res 1, pair $k: 1 rank wall $w1 s (loop $l1 s), 2 ranks wall $w2 s (loop $l2 s): 1 -> 2 ranks $rw (loops $rl, Pair sections $rp)"
  walls+=("$rw") loops+=("$rl") pairs+=("$rp")
  if [ "${CEILING:-0}" = 1 ]; then
    run 1 "$k" twin_a >"$OUT/twin_a.$k.txt" &
    twin_a=$!
    run 1 "$k" twin_b >"$OUT/twin_b.$k.txt" &
    twin_b=$!
    # a failed copy stops the script (set -e), as the other runs do
    wait "$twin_a"
    wait "$twin_b"
    read -r wa _ _ <"$OUT/twin_a.$k.txt"
    read -r wb _ _ <"$OUT/twin_b.$k.txt"
    slower=$(awk -v a="$wa" -v b="$wb" 'BEGIN { print (a > b ? a : b) }')
    ceiling=$(awk -v a="$w1" -v s="$slower" 'BEGIN { printf "%.2f", 2 * a / s }')
    share=$(awk -v r="$w1" -v t="$w2" -v c="$ceiling" 'BEGIN { printf "%.3f", r / t / c }')
    echo "bubble res 1, pair $k: two 1-rank copies at once wall $wa s and $wb s: ceiling $ceiling, 2 ranks reach $share of it"
    ceilings+=("$ceiling") shares+=("$share")
  fi
done
stats() { # values...: their median and range (decimals: DIGITS, default 2)
  printf '%s\n' "$@" | sort -g | awk -v d="${DIGITS:-2}" '{ v[NR] = $1 } END {
  m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
  f = "%." d "f"
  printf "median " f " (range " f "-" f ", %d pairs)", m, v[1], v[NR], NR }'; }
echo "bubble res 1, 1 -> 2 ranks speed-up: wall $(stats "${walls[@]}"); loops $(stats "${loops[@]}"); Pair sections $(stats "${pairs[@]}")"
if [ "${CEILING:-0}" = 1 ]; then
  echo "bubble res 1, machine ceiling (wall): $(stats "${ceilings[@]}"); share of it reached: $(DIGITS=3 stats "${shares[@]}")"
fi
# the checkout's commit names the binary only when it is the checkout's own build
built_from="LMP given: not necessarily this checkout's build"
[ "$LMP" -ef "$here/build/lmp" ] && built_from="checkout at $(git -C "$here" rev-parse --short HEAD)"
echo "ranks_speedup: $LMP ($built_from); runs in $OUT"
