#!/usr/bin/env bash
# Speed against a baseline commit on the paper's scene (issue 15).  Builds the baseline's lmp
# in its own git worktree and the current tree's (bench/baseline_tree.sh), then runs, round
# by round, the reference scene (examples/bubble-orifice/bed.in as each checkout has it: res
# 1, case A, v_inj 10 m/s, 0.05 s of settling and 0.30 s after the jump) with the baseline
# and the current binary side by side, on 2 ranks and then on 1 rank, and last the 3-D bed
# of bench/bed3d.in on 2 ranks with both.  Each run starts right after the other of its
# pair, so the two see the same machine.  bench/speed_vs_baseline.py then prints per pair
# the wall times and their ratio, the median speed-up with its spread, the 1 -> 2 ranks
# speed-up of each binary, the D_e(t) difference from the baseline at every thermo sample
# and the detachment times, the LAMMPS timing breakdown, and the 3-D particle-steps/s.
#
#   bench/speed_vs_baseline.sh [BASE]      BASE = baseline commit (default 5db4c4f)
#
# Environment: PAIRS (rounds, default 3), STEPS3D (steps of the 3-D bed, default 300),
# VARS (-var options for the current binary's bubble runs; default "-var dtadapt 0.7 -var
# gasevery 4 -var thermo 80"; VARS=" " runs bed.in's defaults), GASEVERY3D (the 3-D bed's
# gas interval for the current binary, default 2),
# BASE_VARS (the same for the baseline's), OUT (folder of the runs, default a new
# ${TMPDIR:-/tmp}/sdph_speed.XXXX; REUSE=1 keeps its complete runs), JOBS (build jobs),
# BASE_DIR / CURRENT / LMP / BUILD_CURRENT as in bench/compare_thermo.sh.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
base=${1:-5db4c4f}
JOBS=${JOBS:-2}
PAIRS=${PAIRS:-3}
STEPS3D=${STEPS3D:-300}
# the current tree's fast settings of the scene (bench/README.md "Speed against the baseline"):
# the timestep follows 0.7 of the pair's limit, the gas every 4 steps, thermo (the D_e samples)
# about every 0.01 s as the baseline's
VARS=${VARS:--var dtadapt 0.7 -var gasevery 4 -var thermo 80}
BASE_VARS=${BASE_VARS:-}
tag=speed_vs_baseline
# shellcheck source=bench/baseline_tree.sh
. "$here/bench/baseline_tree.sh"
OUT=${OUT:-$(mktemp -d "${TMPDIR:-/tmp}/sdph_speed.XXXX")}
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)

run() { # scene side ranks round: one run in OUT/scene.side.npN.round, its wall time in wall
  local scene=$1 side=$2 np=$3 k=$4 tree lmp vars launch=() input
  local dir=$OUT/$scene.$side.np$np.$k
  if [ "${REUSE:-0}" = 1 ] && [ -s "$dir/wall" ]; then return 0; fi
  if [ "$side" = base ]; then tree=$BASE_DIR lmp=$base_lmp vars=$BASE_VARS; else tree=$CURRENT lmp=$cur_lmp vars=$VARS; fi
  [ "$np" -gt 1 ] && launch=("${mpi[@]}")
  rm -rf "$dir" && mkdir -p "$dir"
  if [ "$scene" = bubble ]; then
    input=bed.in
    cp "$tree/examples/bubble-orifice/bed.in" "$dir/"    # LAMMPS reads its input as it goes
  else
    input=bed3d.in
    cp "$here/bench/bed3d.in" "$dir/"
    vars="-var steps $STEPS3D"
    if [ "$side" = base ]; then vars+=" -var rhokw rho_s"; fi
    if [ "$side" = current ]; then vars+=" -var gasevery ${GASEVERY3D:-2}"; fi
  fi
  local start end
  start=$(date +%s.%N)
  # shellcheck disable=SC2086
  (cd "$dir" && "${launch[@]}" "$lmp" -in "$input" -var pot "$tree/potentials" $vars \
     -log log.lammps -screen none) || {
    echo "FAILED: $scene with the $side binary on $np rank(s) ($dir/log.lammps):" >&2
    tail -5 "$dir/log.lammps" >&2
    return 1
  }
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f\n", b - a }' >"$dir/wall"
  echo "$tag: $scene $side np$np round $k: $(cat "$dir/wall") s"
}

for k in $(seq 1 "$PAIRS"); do
  for np in 2 1; do
    run bubble base "$np" "$k"
    run bubble current "$np" "$k"
  done
done
for k in $(seq 1 "$PAIRS"); do
  run bed3d base 2 "$k"
  run bed3d current 2 "$k"
done
python3 "$here/bench/speed_vs_baseline.py" "$OUT" "$PAIRS"
echo "$tag: baseline $base_sha ($base_lmp) against $CURRENT ($cur_lmp); runs in $OUT"
