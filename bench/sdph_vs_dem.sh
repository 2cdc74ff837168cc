#!/bin/sh
# SDPH against CFD-DEM on the jet-bubbling bed of examples/jet-bed (issue 18): the DEM pour
# (in.dem -var start pour: the grains fall from a loose lattice and settle, without gas; the
# bed is written to OUT/dem_bed.data once), the DEM run (in.dem -var start poured, every
# grain a GRANULAR sphere, from that bed) once, then SDPH (in.sdph) at PPC particles per gas
# cell along each axis (default "1 2 3 4": spacings 5, 2.5, 1.67, 1.25 mm, 75 to 4.7 grains
# of the DEM slab per particle), all on 2 ranks, TEND = 0.07 s after the jump of the orifice
# to VINJ m/s (default 10; at 3 m/s neither model forms a bubble larger than three cells,
# doc/validation/dem.md): the bubble erupts at about 0.072 s, and SDPH at ppc 2 stopped at
# 0.074 s with a non-finite density after particles thrown against the lid exceeded
# fix wall/penalty's time-step limit; then
# bench/sdph_vs_dem.py prints per run the wall time and CPU time on 2 ranks, grain- or
# particle-steps per second, D_e(t) at the thermo samples, the detachment, the bed pressure
# drop before the jump, max |D_e - D_e(DEM)| over the growth and the cost ratio DEM/SDPH,
# and plots D_e(t) of all runs (OUT/sdph_vs_dem.png, copied to doc/validation/figures/FIG,
# default sdph_vs_dem.png; DEM_REF=file compares the DEM series with another DEM run's).
#   bench/sdph_vs_dem.sh [lmp] ; PPC="1 2 3 4" TEND=0.07 OUT=dir NP=2 override;
#   REUSE=1 keeps the runs of OUT whose log is complete, whatever their VINJ, and the
#   poured bed OUT/dem_bed.data (the DEM run took 15-45 minutes here); SKIP_DEM=1 runs only
#   the SDPH spacings (no pour, no DEM run, no comparison), to run them first.  SDPH
#   settles for SDPH_SETTLE (0.1 s: the pseudo-fluid bed rings at its sound speed for that
#   long, tests/lammps/test_jet_bed.cpp), DEM for DEM_SETTLE (0.1 s at U_mf from the
#   poured bed: it is over-carried, lifts and expands, and after 0.05 s it still swung,
#   doc/validation/dem.md); both series count time from the jump.  VTK=1 writes the gas grids (DEM
#   every 0.02 s, SDPH every 0.01 s; with DTADAPT every 25 ppc^2 steps, about 3 ms) for
#   porosity maps.  GASDT (default 4e-5 s) is the gas step of both models (jet_bed.in
#   gasdt: DEM solves the gas every GASDT / 8e-6 steps, SDPH every ppc steps of GASDT / ppc);
#   DTADAPT=f (default 0, the fixed step) runs SDPH with fix sdph/dt at f of the pair's
#   time-step limit, at most GASDT / gasevery (in.sdph dtadapt), its runs ended by time,
#   its series every 0.2 ms (in.sdph sample: its 2 ms thermo samples fall off the DEM's).
set -e
here=$(cd "$(dirname "$0")/.." && pwd)
lmp=${1:-$here/build/lmp}
PPC=${PPC:-"1 2 3 4"}
TEND=${TEND:-0.07}
NP=${NP:-2}
VINJ=${VINJ:-10}
DEM_SETTLE=${DEM_SETTLE:-0.1}
SDPH_SETTLE=${SDPH_SETTLE:-0.1}
GASDT=${GASDT:-4e-5}
DTADAPT=${DTADAPT:-0}
OUT=${OUT:-${TMPDIR:-/tmp}/sdph_vs_dem_bench}
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
cp "$here/examples/jet-bed/jet_bed.in" "$here/examples/jet-bed/in.dem" \
  "$here/examples/jet-bed/in.sdph" "$OUT/"    # LAMMPS reads its input as it goes
cd "$OUT"
complete() {    # a run that printed its result (the adaptive SDPH run has more Loop lines)
  [ "${REUSE:-0}" = 1 ] || return 1
  grep -q '^JETBED [a-z]* result' "$1" 2>/dev/null
}
run() {    # run LOG INPUT VARS...
  log=$1 input=$2
  shift 2
  mpirun --allow-run-as-root --oversubscribe -np "$NP" "$lmp" -in "$input" "$@" \
    -var pot "$here/potentials" -var tend "$TEND" -var vinj "$VINJ" -var gasdt "$GASDT" \
    -log "$log" -screen none
}
vtk_dem=0 vtk_sdph=0
[ "${VTK:-0}" = 1 ] && vtk_dem=2500
poured() {
  [ "${REUSE:-0}" = 1 ] && [ -s dem_bed.data ] && grep -q '^JETBED dem poured' log.pour 2>/dev/null
}
if [ "${SKIP_DEM:-0}" != 1 ]; then
  poured || run log.pour in.dem -var start pour -var bed dem_bed.data
  complete log.dem || run log.dem in.dem -var start poured -var bed dem_bed.data \
    -var settle "$DEM_SETTLE" -var thermo 250 -var series dem_bubble.txt -var vtk "$vtk_dem"
fi
for p in $PPC; do
  thermo=$((50 * p))    # 2 ms at the fixed step; 0: in.sdph takes 2 ms at its start's step
  if [ "$DTADAPT" = 0 ]; then
    [ "${VTK:-0}" = 1 ] && vtk_sdph=$((250 * p))
  else    # the series every 0.2 ms: the adaptive step's samples are off the DEM's
    thermo=0 sample=2e-4
    [ "${VTK:-0}" = 1 ] && vtk_sdph=$((25 * p * p))
  fi
  complete "log.sdph$p" || run "log.sdph$p" in.sdph -var ppc "$p" -var settle "$SDPH_SETTLE" \
    -var thermo "$thermo" -var series "sdph_bubble$p.txt" -var vtk "$vtk_sdph" \
    -var dtadapt "$DTADAPT" -var sample "${sample:-0}"
done
[ "${SKIP_DEM:-0}" = 1 ] && exit 0
/usr/bin/python3 "$here/bench/sdph_vs_dem.py" "$OUT" $PPC
mkdir -p "$here/doc/validation/figures"
cp "$OUT/sdph_vs_dem.png" "$here/doc/validation/figures/${FIG:-sdph_vs_dem.png}"
