# Sourced by bench/compare_thermo.sh and bench/speed_vs_baseline.sh: the baseline commit's
# lmp built in its own git worktree, and the current tree's lmp.
#   in:  here (checkout holding bench/), base (commit), JOBS, BASE_DIR, CURRENT, LMP,
#        BUILD_CURRENT, tag (the calling script's name, for messages)
#   out: base_sha, BASE_DIR, base_lmp, CURRENT, cur_lmp, mpi (mpirun -np 2 ... as an array)
# BASE_DIR defaults to ${TMPDIR:-/tmp}/sdph-baseline-<sha>: made with git worktree add
# --detach, built once into BASE_DIR/build and reused; ccache keys are relative to the
# checkout (CCACHE_BASEDIR, CCACHE_NOHASHDIR), so a rebuild is mostly cache hits.
export CCACHE_NOHASHDIR=1
base_sha=$(git -C "$here" rev-parse --verify "$base^{commit}")
BASE_DIR=${BASE_DIR:-${TMPDIR:-/tmp}/sdph-baseline-${base_sha:0:12}}
mpi=(mpirun -np 2 --oversubscribe)
if [ "$(id -u)" = 0 ]; then
  mpi+=(--allow-run-as-root)
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
if [ ! -e "$BASE_DIR/.git" ]; then
  echo "$tag: git worktree of $base_sha at $BASE_DIR"
  git -C "$here" worktree add --detach "$BASE_DIR" "$base_sha" >/dev/null
fi
have=$(git -C "$BASE_DIR" rev-parse HEAD)
if [ "$have" != "$base_sha" ]; then
  echo "$tag: $BASE_DIR is at $have, not $base_sha (set BASE_DIR)" >&2
  exit 2
fi
build_tree() { # checkout [configure args]: configure once, then build only lmp
  local tree=$1
  shift
  if [ -f "$tree/build/CMakeCache.txt" ]; then
    CCACHE_BASEDIR="$tree" cmake --build "$tree/build" --target lmp -j "$JOBS" >/dev/null
  elif [ $# -gt 0 ]; then
    CCACHE_BASEDIR="$tree" cmake -S "$tree" -B "$tree/build" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
    CCACHE_BASEDIR="$tree" cmake --build "$tree/build" --target lmp -j "$JOBS" >/dev/null
  else
    (cd "$tree" && CCACHE_BASEDIR="$tree" JOBS=$JOBS tools/bootstrap build)
  fi
}
if [ ! -x "$BASE_DIR/build/lmp" ]; then
  echo "$tag: building the baseline's lmp in $BASE_DIR/build"
  build_tree "$BASE_DIR" -DSDPH_ENABLE_TESTS=OFF
fi
base_lmp=$BASE_DIR/build/lmp
CURRENT=$(cd "${CURRENT:-$here}" && pwd)
if [ -n "${LMP:-}" ]; then
  cur_lmp=$LMP
else
  [ "${BUILD_CURRENT:-1}" = 1 ] && build_tree "$CURRENT"
  cur_lmp=$CURRENT/build/lmp
fi
