#!/usr/bin/env bash
# One command to set everything up on a fresh Debian 12 machine, then either
#   tools/setup.sh demo   build, then run the default demo (examples/triaxial, scale demo)
#   tools/setup.sh test   build, then run every test (ctest); .ci/run calls this
#   tools/setup.sh build  build only
# Idempotent: installs only missing Debian packages, reuses the cached LAMMPS
# build (tools/lammps-build.sh, cache in ${MEMBRANE_CACHE:-~/.cache/membrane}).
# Environment: MEMBRANE_JOBS (default: all cores), MEMBRANE_BUILD_DIR (default build),
# MEMBRANE_CMAKE_ARGS (extra -D options, e.g. "-D MEMBRANE_WITH_KSPACE=ON").
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT"
WHAT=${1:-demo}
case $WHAT in demo|test|build) ;; *) echo "usage: tools/setup.sh demo|test|build" >&2; exit 2 ;; esac
BUILD=${MEMBRANE_BUILD_DIR:-$ROOT/build}
JOBS=${MEMBRANE_JOBS:-$(nproc)}
t0=$(date +%s)
stamp() { echo "setup: [$(( $(date +%s) - t0 )) s] $*"; }

# 1. Debian packages (only what is missing; no other download of any kind;
#    valgrind: the hardening_valgrind test; patch: tools/patches;
#    python3-sphinx: the docs build, test docs_sphinx)
PKGS=(build-essential cmake ccache git pkg-config xz-utils ca-certificates
      libopenmpi-dev openmpi-bin libpng-dev libjpeg-dev zlib1g-dev
      libyaml-dev libgtest-dev libgmock-dev googletest python3 python3-numpy python3-matplotlib
      valgrind patch python3-sphinx)
if grep -q "MEMBRANE_WITH_KSPACE=ON" <<< "${MEMBRANE_CMAKE_ARGS:-}"; then PKGS+=(libfftw3-dev); fi
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  stamp "installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -q
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# 2. configure and build (LAMMPS + MEMBRANE from the cache, plugin, tests)
export CCACHE_DIR=${MEMBRANE_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/membrane}/ccache
export CCACHE_BASEDIR=$ROOT CCACHE_NOHASHDIR=1
stamp "configuring $BUILD"
# shellcheck disable=SC2086
cmake -S "$ROOT" -B "$BUILD" -D CMAKE_CXX_COMPILER_LAUNCHER=ccache ${MEMBRANE_CMAKE_ARGS:-} > /dev/null
stamp "building (LAMMPS is reused from the cache when its key matches)"
cmake --build "$BUILD" -j "$JOBS"
stamp "built: $BUILD/lmp"

# 3. what was asked for
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
# Open MPI binds the ranks of every mpirun -np 1|2 to cores 0 (and 1): the
# tests that ctest -j runs side by side would all share core 0
export OMPI_MCA_hwloc_base_binding_policy=${OMPI_MCA_hwloc_base_binding_policy:-none}
case $WHAT in
  test)
    stamp "running all tests"
    ctest --test-dir "$BUILD" -j "$JOBS" --output-on-failure
    stamp "all tests passed" ;;
  demo)
    stamp "running the demo (examples/triaxial, scale demo)"
    bash "$ROOT/examples/triaxial/run.sh" demo "$BUILD/lmp"
    stamp "demo done: plots and numbers in examples/triaxial/out-demo/" ;;
  build) ;;
esac
