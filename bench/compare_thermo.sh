#!/usr/bin/env bash
# Behaviour unchanged?  Runs the same scenes with LAMMPS built from a baseline commit and
# from the current tree, each scene from the input of its own checkout (so a baseline with
# the old keyword spellings runs its own bed.in), and compares the thermo tables of the two
# log.lammps digit for digit (the rows between each "Step ..." header and "Loop time",
# header included).  Prints per scene IDENTICAL, or the first differing row and how many
# differ; exits non-zero on any difference or failed run.
#
#   bench/compare_thermo.sh [BASE]          BASE = baseline commit (default 5db4c4f)
#
# Scenes (SCENES, default all three):
#   bubble-np1  examples/bubble-orifice/bed.in, res 1, 1 rank
#   bubble-np2  the same on 2 ranks, with -var balance 0: bed.in's default fix balance
#               'weight time' moves the cut by the measured pair time, so two runs of one
#               binary differ (BALANCE2=1 keeps it, for a look)
#   hot         examples/bubble-orifice-hot/bed_hot.in, res 1, 1 rank
# Environment:
#   CURRENT    checkout of the current tree (default: the one holding this script)
#   LMP        its binary (default CURRENT/build/lmp; rebuilt with cmake --build first
#              unless BUILD_CURRENT=0; built with tools/bootstrap if there is no build)
#   BASE_DIR   git worktree of the baseline (default ${TMPDIR:-/tmp}/sdph-baseline-<sha>;
#              made with git worktree add --detach, built once into BASE_DIR/build and
#              reused; ccache keys are relative to the checkout, so it is mostly cache hits)
#   JOBS       build jobs (default 2)
#   RUN_STEPS  shorten: N steps of settling and N after the jump at the scenes' dt 5e-5 s
#              (default: their own 0.05 s + 0.30 s = 1000 + 6000 steps), thermo every
#              THERMO steps (default N/10 when shortened, the scenes' 200 otherwise)
#   VARS       further -var options for every run (e.g. VARS="-var res 2")
#   OUT        folder of the runs (default a new ${TMPDIR:-/tmp}/sdph_compare_thermo.XXXX);
#              each run in its own subfolder, its log kept there
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
base=${1:-5db4c4f}
JOBS=${JOBS:-2}
SCENES=${SCENES:-"bubble-np1 bubble-np2 hot"}
VARS=${VARS:-}
tag=compare_thermo
# shellcheck source=bench/baseline_tree.sh
. "$here/bench/baseline_tree.sh"

# --- runs ------------------------------------------------------------------------------
short=()
if [ -n "${RUN_STEPS:-}" ]; then
  t=$(awk -v n="$RUN_STEPS" 'BEGIN { printf "%.10g", n * 5e-5 }')
  short=(-var settle "$t" -var tend "$t" -var thermo "${THERMO:-$(((RUN_STEPS + 9) / 10))}")
elif [ -n "${THERMO:-}" ]; then
  short=(-var thermo "$THERMO")
fi
OUT=${OUT:-$(mktemp -d "${TMPDIR:-/tmp}/sdph_compare_thermo.XXXX")}
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)

run_scene() { # scene side checkout lmp -> prints the run's log path
  local scene=$1 side=$2 tree=$3 lmp=$4 dir=$OUT/$1/$2 input launch=()
  local vars=(-var pot "$tree/potentials" -var res 1)
  case $scene in
    bubble-np1) input=examples/bubble-orifice/bed.in ;;
    bubble-np2) input=examples/bubble-orifice/bed.in; launch=("${mpi[@]}")
                [ "${BALANCE2:-0}" = 1 ] || vars+=(-var balance 0) ;;
    hot) input=examples/bubble-orifice-hot/bed_hot.in ;;
    *) echo "compare_thermo: unknown scene $scene (bubble-np1 bubble-np2 hot)" >&2; return 2 ;;
  esac
  rm -rf "$dir" && mkdir -p "$dir/gas"
  cp "$tree/$input" "$dir/"      # LAMMPS reads its input as it goes
  # shellcheck disable=SC2086
  (cd "$dir" && "${launch[@]}" "$lmp" -in "$(basename "$input")" "${vars[@]}" "${short[@]}" \
     $VARS -log log.lammps -screen none) || {
    echo "FAILED: $scene with the $side binary ($dir/log.lammps):" >&2
    tail -5 "$dir/log.lammps" >&2
    return 1
  }
}
thermo_rows() { # the thermo tables of a log: header and rows, up to each "Loop time"
  awk '$1 == "Step" {on = 1} /^Loop time/ {on = 0} on && ($1 == "Step" || $1 ~ /^[0-9]+$/)' "$1"
}

status=0
for scene in $SCENES; do
  ok=1
  run_scene "$scene" base "$BASE_DIR" "$base_lmp" || ok=0
  run_scene "$scene" current "$CURRENT" "$cur_lmp" || ok=0
  if [ $ok = 0 ]; then status=1; continue; fi
  b=$OUT/$scene/base/thermo.txt c=$OUT/$scene/current/thermo.txt
  thermo_rows "$OUT/$scene/base/log.lammps" >"$b"
  thermo_rows "$OUT/$scene/current/log.lammps" >"$c"
  nb=$(wc -l <"$b") nc=$(wc -l <"$c")
  if [ "$nb" -lt 2 ]; then
    echo "$scene: FAILED, no thermo rows in $OUT/$scene/base/log.lammps"; status=1; continue
  fi
  if cmp -s "$b" "$c"; then
    echo "$scene: IDENTICAL ($nb thermo lines)"
  else
    status=1
    awk -v scene="$scene" -v nb="$nb" -v nc="$nc" '
      NR == FNR { base[FNR] = $0; next }
      { cur[FNR] = $0 }
      END {
        n = (nb > nc) ? nb : nc
        for (i = 1; i <= n; i++)
          if (base[i] != cur[i]) { if (!first) first = i; count++ }
        printf "%s: DIFFERENT, %d of %d thermo lines differ (base %d lines, current %d); first, line %d:\n",
               scene, count, n, nb, nc, first
        printf "  base:    %s\n  current: %s\n", base[first], cur[first]
      }' "$b" "$c"
  fi
done
echo "compare_thermo: baseline $base_sha ($base_lmp) against $CURRENT ($cur_lmp); runs in $OUT"
exit $status
