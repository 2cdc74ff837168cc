#!/usr/bin/env bash
# Same bubble-orifice input with two lmp binaries: max relative difference of the final
# particle state (x y vx vy rho theta, sorted by id).  For changes that must keep the
# results of pair sdph/ktgf up to round-off (speed work):
#   bench/pair_compare.sh OLD_LMP NEW_LMP [extra -var args for bed.in]
# Defaults: -var res 2 -var settle 0.01 -var tend 0.01 (200 + 200 steps), one rank; NP=2
# runs both on two MPI ranks (mpirun).
# Round-off differences stay ~1e-12 and grow slowly (the bed is chaotic); a change of the
# physics shows as > 1e-6 within 100 steps.
set -euo pipefail
old=$(realpath "$1") new=$(realpath "$2")
shift 2
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
args=(-var res 2 -var settle 0.01 -var tend 0.01 "$@")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/compare.in" <<IN
include ${top}/examples/bubble-orifice/bed.in
compute cmp_state grains property/atom rho theta
dump cmp_final grains custom 1 final.dump id x y vx vy c_cmp_state[1] c_cmp_state[2]
dump_modify cmp_final sort id format float %.17g
run 0 post no
IN
for which in old new; do
  mkdir -p "$work/$which"
  bin=$old
  [ "$which" = new ] && bin=$new
  launch=()
  [ "${NP:-1}" -gt 1 ] && launch=(mpirun -np "$NP" --oversubscribe)
  (cd "$work/$which" && "${launch[@]}" "$bin" -in ../compare.in -log log.lammps -screen none \
     -var pot "$top/potentials" -var series bubble.txt "${args[@]}")
done
python3 - "$work/old/final.dump" "$work/new/final.dump" <<'PY'
import sys
def load(path):
    lines = open(path).read().splitlines()
    start = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS")) + 1
    return [[float(v) for v in l.split()] for l in lines[start:]]
a, b = load(sys.argv[1]), load(sys.argv[2])
assert len(a) == len(b) and all(p[0] == q[0] for p, q in zip(a, b)), "different atoms"
worst = 0.0
for k, name in enumerate(["x", "y", "vx", "vy", "rho", "theta"], start=1):
    scale = max(abs(p[k]) for p in a)
    diff = max(abs(p[k] - q[k]) for p, q in zip(a, b))
    d = diff / scale if scale > 0 else diff
    worst = max(worst, d)
    print(f"{name:6s} max |new - old| / max |old| = {d:.3e}")
print(f"atoms {len(a)}: max relative difference {worst:.3e}")
PY
