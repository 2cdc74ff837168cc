#!/bin/sh
# Build and run the gas-step benchmark (LAMMPS-free, serial): bench/fvm_gas_step.sh [steps] [tol]
set -e
here=$(cd "$(dirname "$0")/.." && pwd)
out=${TMPDIR:-/tmp}/sdph_fvm_gas_step
g++ -std=c++17 -O2 -march=native -I"$here/src/SDPH" "$here/bench/fvm_gas_step.cpp" \
  "$here"/src/SDPH/sdph_fvm_*.cpp "$here/src/SDPH/sdph_drag.cpp" -o "$out"
"$out" "$@"
