#!/usr/bin/env bash
# The machine's interruptions of each core, measured at once on all of them
# (bench/cpu_gaps.c): bench/cpu_gaps.sh [SECONDS, default 15]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin=${TMPDIR:-/tmp}/sdph_cpu_gaps
cc -O2 -Wall -Wextra -o "$bin" "$here/bench/cpu_gaps.c"
for cpu in $(seq 0 $(($(nproc) - 1))); do
  taskset -c "$cpu" "$bin" "${1:-15}" "cpu$cpu" &
done
wait
