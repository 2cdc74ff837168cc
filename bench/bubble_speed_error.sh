#!/bin/sh
# Speed against error on the paper's bubble scene (examples/bubble-orifice/bed.in, case A,
# v_inj = 10 m/s): runs the scene at resolutions RES (SDPH spacing 5.7 mm x res and grid
# 11.4 mm x res refined together; grains per particle follow the particle mass) for
# 0.30 s after the jump on one rank, then the reference resolution REF (the paper's, res 1)
# on two ranks, and prints per resolution the wall time, particle-steps per second and the
# D_e(t) error against the finest run (max over t <= 0.25 s), the LAMMPS timing breakdown
# (Pair / Modify / Comm) of the reference run on 1 and 2 ranks, and plots error vs wall time
# (bench/bubble_speed_error.png).
#   bench/bubble_speed_error.sh [lmp] ; RES="2 1.25 1 0.5" REF=1 TEND=0.30 OUT=dir override;
#   EXTRA adds -var options to the reference 1-rank run (e.g. EXTRA="-var dump 500 -var vtk
#   500" for figures); REUSE=1 keeps the runs of OUT whose log is complete.  Atoms that leave
#   the box are counted (lost warn) and reported, not fatal.  Last, the 2-rank speed-up this
#   machine allows (a short 1-rank run alone, then two copies at once) and the speed-up from
#   three alternating pairs of short 1- and 2-rank runs.
set -e
here=$(cd "$(dirname "$0")/.." && pwd)
lmp=${1:-$here/build/lmp}
RES=${RES:-"2 1.25 1 0.5"}
REF=${REF:-1}
TEND=${TEND:-0.30}
OUT=${OUT:-${TMPDIR:-/tmp}/sdph_bubble_bench}
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
cp "$here/examples/bubble-orifice/bed.in" "$OUT/bed.in"    # LAMMPS reads its input as it goes
cd "$OUT"
mkdir -p gas
finest=$(for r in $RES; do echo "$r"; done | sort -g | head -1)
complete() {
  [ "${REUSE:-0}" = 1 ] || return 1
  n=$(grep -c '^Loop time' "$1" 2>/dev/null) || n=0
  [ "$n" -ge 2 ]
}
for r in $RES; do
  extra=
  [ "$r" = "$REF" ] && extra=$EXTRA
  complete "log.res$r.np1" && continue
  "$lmp" -in bed.in $extra -var pot "$here/potentials" -var res "$r" -var tend "$TEND" -var thermo 100 -var lost warn \
    -var series "bubble_res$r.txt" -log "log.res$r.np1" -screen none
done
complete "log.res$REF.np2" ||
  mpirun --allow-run-as-root --oversubscribe -np 2 "$lmp" -in bed.in -var pot "$here/potentials" \
    -var res "$REF" -var tend "$TEND" -var thermo 100 -var lost warn -var series "bubble_res$REF.np2.txt" \
    -log "log.res$REF.np2" -screen none
# What this machine allows a 2-rank run: the reference scene shortened (500 steps), on one
# rank alone, then two independent copies at once (one per core, no MPI between them).  A
# perfectly parallel code on 2 ranks can be at most 2 x (alone / slower of the pair) faster.
short_run() {
  mkdir -p "$1"
  (cd "$1" && "$lmp" -in "$OUT/bed.in" -var pot "$here/potentials" -var res "$REF" -var settle 0.005 \
    -var tend 0.02 -log "$OUT/log.$1" -screen none)
}
short_run alone
short_run pair_a &
short_run pair_b
wait
# The speed-up again from three alternating pairs of shorter runs (1000 steps after 200 of
# settling), 1 rank then 2: the machine's speed drifts over the minutes of the full runs.
for k in 1 2 3; do
  "$lmp" -in bed.in -var pot "$here/potentials" -var res "$REF" -var settle 0.01 -var tend 0.05 \
    -var series alt.txt -log "log.alt$k.np1" -screen none
  mpirun --allow-run-as-root --oversubscribe -np 2 "$lmp" -in bed.in -var pot "$here/potentials" \
    -var res "$REF" -var settle 0.01 -var tend 0.05 -var series alt.txt -log "log.alt$k.np2" \
    -screen none
done
/usr/bin/python3 "$here/bench/bubble_speed_error.py" "$OUT" "$finest" "$REF" $RES
