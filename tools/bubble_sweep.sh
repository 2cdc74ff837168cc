#!/bin/sh
# Sweeps of the bubble-orifice scene (examples/bubble-orifice/bed.in) as in the paper:
# v_inj = 5, 10, 15, 20 m/s with case A (Fig. 9) and cases A, B, C at 10 m/s (Fig. 10, Table 3),
# then a summary table (tools/bubble_summary.py) and D_e(t) plots (tools/plot_bubble.py).
#   tools/bubble_sweep.sh [lmp]   env: RES (default 1), TEND (default 0.40), OUT, NP (ranks, default 1)
set -e
here=$(cd "$(dirname "$0")/.." && pwd)
lmp=${1:-$here/build/lmp}
RES=${RES:-1}
TEND=${TEND:-0.40}
NP=${NP:-1}
OUT=${OUT:-${TMPDIR:-/tmp}/sdph_bubble_sweep}
mkdir -p "$OUT"
cp "$here/examples/bubble-orifice/bed.in" "$OUT/bed.in"    # LAMMPS reads its input as it goes
cd "$OUT"
run() {    # run NAME CASE VINJ
  if [ "$NP" -gt 1 ]; then launcher="mpirun --allow-run-as-root --oversubscribe -np $NP"; else launcher=; fi
  $launcher "$lmp" -in bed.in -var pot "$here/potentials" -var res "$RES" -var tend "$TEND" \
    -var case "$2" -var vinj "$3" -var thermo 100 -var series "$1.txt" -log "log.$1" -screen none
}
for v in 5 10 15 20; do run "A_v$v" A "$v"; done
for c in B C; do run "${c}_v10" "$c" 10; done
/usr/bin/python3 "$here/tools/bubble_summary.py" A_v5.txt A_v10.txt A_v15.txt A_v20.txt B_v10.txt C_v10.txt | tee summary.txt
/usr/bin/python3 "$here/tools/plot_bubble.py" diameter A_v5.txt A_v10.txt A_v15.txt A_v20.txt --vinj 10 -o vinj.png
/usr/bin/python3 "$here/tools/plot_bubble.py" diameter A_v10.txt B_v10.txt C_v10.txt --vinj 10 -o cases.png
