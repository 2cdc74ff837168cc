#!/bin/sh
# Speed against error on the paper's bubble scene (examples/bubble-orifice/bed.in, case A,
# v_inj = 10 m/s): runs the scene at resolutions RES (SDPH spacing 5.7 mm x res and grid
# 11.4 mm x res refined together; grains per particle follow the particle mass) for
# 0.30 s after the jump on one rank, then the finest on two ranks, and prints per resolution
# the wall time, particle-steps per second and the D_e(t) error against the finest run (max
# over t <= 0.25 s), the LAMMPS timing breakdown (Pair / Modify / Comm) of the finest run on
# 1 and 2 ranks, and plots error vs wall time (bench/bubble_speed_error.png).
#   bench/bubble_speed_error.sh [lmp] ; RES="2 1.25 1" TEND=0.30 OUT=dir override; EXTRA adds
#   -var options to the finest 1-rank run (e.g. EXTRA="-var dump 500 -var vtk 500" for figures)
set -e
here=$(cd "$(dirname "$0")/.." && pwd)
lmp=${1:-$here/build/lmp}
RES=${RES:-"2 1.25 1"}
TEND=${TEND:-0.30}
OUT=${OUT:-${TMPDIR:-/tmp}/sdph_bubble_bench}
mkdir -p "$OUT"
cp "$here/examples/bubble-orifice/bed.in" "$OUT/bed.in"    # LAMMPS reads its input as it goes
cd "$OUT"
finest=
finest_res=$(echo $RES | awk '{print $NF}')
mkdir -p gas
for r in $RES; do
  extra=
  [ "$r" = "$finest_res" ] && extra=$EXTRA
  "$lmp" -in bed.in $extra -var pot "$here/potentials" -var res "$r" -var tend "$TEND" -var thermo 100 \
    -var series "bubble_res$r.txt" -log "log.res$r.np1" -screen none
  finest=$r
done
mpirun --allow-run-as-root --oversubscribe -np 2 "$lmp" -in bed.in -var pot "$here/potentials" \
  -var res "$finest" -var tend "$TEND" -var thermo 100 -var series "bubble_res$finest.np2.txt" \
  -log "log.res$finest.np2" -screen none
/usr/bin/python3 "$here/bench/bubble_speed_error.py" "$OUT" "$finest" $RES
