#!/usr/bin/env bash
# Developer's incremental build of LAMMPS + (part of) MEMBRANE, sharing ccache
# objects with tools/lammps-build.sh (same relative compile lines).
# usage: tools/dev-build.sh NAME [GLOB ...]
#   NAME  a private build name (one per developer/helper): $CACHE/build/dev-NAME
#   GLOB  which files of src/MEMBRANE to compile in (default: all); each is
#         symlinked, so edits are picked up by the next call without copying.
# Prints the build directory; its lmp is $CACHE/build/dev-NAME/lmp.
set -euo pipefail
HERE=$(cd "$(dirname "$0")/.." && pwd)
CACHE=${MEMBRANE_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/membrane}
NAME=${1:?usage: dev-build.sh NAME [GLOB ...]}; shift
[ $# -gt 0 ] || set -- '*'
SRC=$("$HERE/tools/fetch-lammps.sh")
BDIR=$CACHE/build/dev-$NAME
mkdir -p "$BDIR/membrane/MEMBRANE"
find "$BDIR/membrane/MEMBRANE" -maxdepth 1 -type l -delete
for g in "$@"; do
  for f in "$HERE"/src/MEMBRANE/$g; do [ -e "$f" ] && ln -sfn "$f" "$BDIR/membrane/MEMBRANE/$(basename "$f")"; done
done
ln -sfn "$HERE/src/MEMBRANE/membrane_contact.h" "$BDIR/membrane/MEMBRANE/membrane_contact.h"
cp "$HERE/cmake/membrane-in-lammps.cmake" "$BDIR/membrane/"
export CCACHE_DIR=$CACHE/ccache CCACHE_BASEDIR=$CACHE CCACHE_NOHASHDIR=1
# same options as tools/lammps-build.sh (kept in one place: sourced from there)
OPTS=$(sed -n '/^OPTS=(/,/)/p' "$HERE/tools/lammps-build.sh" | tr -d '()' | sed 's/^OPTS=//')
cd "$BDIR"
if [ ! -f CMakeCache.txt ]; then
  # shellcheck disable=SC2086
  cmake -S "$SRC/cmake" -B . $OPTS -D PKG_KSPACE=OFF \
    -D CMAKE_CXX_COMPILER_LAUNCHER=ccache -D CMAKE_C_COMPILER_LAUNCHER=ccache \
    -D CMAKE_PROJECT_lammps_INCLUDE="$BDIR/membrane/membrane-in-lammps.cmake" \
    -D MEMBRANE_PACKAGE_DIR="$BDIR/membrane/MEMBRANE" > cmake-configure.log 2>&1 \
    || { tail -30 cmake-configure.log >&2; exit 1; }
else
  cmake . > cmake-configure.log 2>&1 || { tail -30 cmake-configure.log >&2; exit 1; }
fi
cmake --build . -j "${JOBS:-2}" > build.log 2>&1 \
  || { grep -B2 -A8 -E "error|Error" build.log | head -80 >&2; echo "dev-build: build failed ($BDIR/build.log)" >&2; exit 1; }
echo "$BDIR"
