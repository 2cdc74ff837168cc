#!/usr/bin/env bash
# MPI calls per gas step of the reference scene (issue 15), counted, not timed: builds the
# PMPI interposer bench/mpi_call_count.c, runs examples/bubble-orifice/bed.in (res 1) on NP
# ranks twice under it, ending T0 and T1 s after the jump (the same settling, so the two
# runs agree up to T0 and their difference is the gas steps in between), and prints with
# bench/mpi_call_count.py the calls per gas step of each rank, split by solver phase from
# their call stacks, and the synchronisations (reductions + halo waits) per gas step.
# Deterministic: fix balance off (-var balance 0), so a count changes only with the code.
#
#   bench/mpi_call_count.sh
#
# Environment: LMP (default the tree's build/lmp), NP (ranks, default 2), VARS (default
# "-var dtadapt 0.7 -var gasevery 2 -var thermo 80", the bench's fast mode until the gas went
# to every 4 steps, kept so that the counts stay comparable with bench/README.md), T0 / T1 (default
# 0.02 / 0.04 s after the jump: about 190 steps, 95 gas steps), OUT (folder of the runs,
# default a new ${TMPDIR:-/tmp}/sdph_mpi_count.XXXX), TRACE=1 (also trace every synchronising
# call and split its time into its own cost and each rank's wait for the other: a timing,
# only meaningful with nothing else running).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
LMP=${LMP:-$here/build/lmp}
NP=${NP:-2}
VARS=${VARS:--var dtadapt 0.7 -var gasevery 2 -var thermo 80}
T0=${T0:-0.02}
T1=${T1:-0.04}
OUT=${OUT:-$(mktemp -d "${TMPDIR:-/tmp}/sdph_mpi_count.XXXX")}
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
mpi=(mpirun -np "$NP" --oversubscribe)
if [ "$(id -u)" = 0 ]; then
  mpi+=(--allow-run-as-root)
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
lib=$OUT/libmpi_call_count.so
mpicc -shared -fPIC -O2 -Wall -Wextra -o "$lib" "$here/bench/mpi_call_count.c" -ldl
every=$(sed -n 's/.*-var gasevery \([0-9]*\).*/\1/p' <<<"$VARS")
every=${every:-4}    # bed.in's default
for t in "$T0" "$T1"; do
  dir=$OUT/tend$t
  rm -rf "$dir" && mkdir -p "$dir"
  cp "$here/examples/bubble-orifice/bed.in" "$dir/"
  # shellcheck disable=SC2086
  (cd "$dir" && "${mpi[@]}" -x LD_PRELOAD="$lib" -x MPI_CALL_COUNT_OUT="$dir/count" \
     -x MPI_CALL_COUNT_STACKS=1 -x MPI_CALL_COUNT_TRACE="${TRACE:-0}" "$LMP" -in bed.in -var pot "$here/potentials" -var res 1 \
     -var balance 0 $VARS -var tend "$t" -log log.lammps -screen none) || {
    echo "mpi_call_count: the run to $t s failed ($dir/log.lammps):" >&2
    tail -5 "$dir/log.lammps" >&2
    exit 1
  }
done
python3 "$here/bench/mpi_call_count.py" "$OUT/tend$T0" "$OUT/tend$T1" "$LMP" "$NP" "$every"
echo "mpi_call_count: $LMP on $NP ranks, $VARS, runs in $OUT"
