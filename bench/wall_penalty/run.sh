#!/bin/sh
# Benchmarks of fix wall/penalty (not tests: they measure and report).
#   1. cost per atom-step: walls by fix wall/reflect (baseline) / six faces / one region / fix wall/region harmonic
#   2. closest approach after an impact vs eps, time step and stepping
# Usage: bench/wall_penalty/run.sh [path/to/lmp]
HERE=$(cd "$(dirname "$0")" && pwd)
LMP=$(realpath "${1:-$HERE/../../build/lmp}")
cd "$HERE" || exit 1
echo "== cost (59319 spheres, 2000 steps, 1 rank)"
for walls in reflect faces region lammps; do
  line=$($LMP -in in.cost -var walls $walls -log none -nocite 2>&1 | grep "Loop time")
  echo "walls=$walls  $line"
done
echo "== impact: closest approach / h and largest vz after contact"
for stepping in exponential explicit; do
  for dt in 1e-5 1e-4; do
    for eps in 100 1000 10000; do
      for speed in 0.1 5; do
        steps=$(python3 -c "print(int(0.05/$dt))")
        $LMP -in in.impact -var speed $speed -var eps $eps -var dt $dt -var stepping $stepping \
             -var steps $steps -log none -nocite 2>&1 | grep "^RESULT" || \
          echo "RESULT speed $speed eps $eps dt $dt stepping $stepping FAILED"
      done
    done
  done
done
