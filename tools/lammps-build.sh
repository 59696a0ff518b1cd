#!/usr/bin/env bash
# Build LAMMPS with the MEMBRANE package compiled in, in a cache directory
# outside the clone, keyed by LAMMPS version, build options and a hash of the
# package sources.  A build whose key exists is reused as it is; a new key
# (one package file changed) rebuilds through ccache, which shares objects
# across keys because every path in the compile lines is relative to the cache
# (ccache base_dir) and the package sources are copied inside the keyed dir.
#
# usage: tools/lammps-build.sh --source LAMMPS_SRC --link DIR [--kspace ON|OFF] [--jobs N] [--bare] [--native]
# --bare builds the same LAMMPS without the MEMBRANE package (for testing
# membraneplugin.so the way a user without MEMBRANE would load it); it shares
# ccache objects with the package build because the compile lines are equal.
# --native compiles LAMMPS for this machine's CPU (-march=native: AVX2/FMA/
# AVX-512 where there are; not portable to older CPUs; results differ from
# the default build at round-off, FMA); the resolved -march is in the key.
# Leaves DIR/lmp, DIR/liblammps.so* and DIR/lammps-build pointing at the build.
set -euo pipefail
HERE=$(cd "$(dirname "$0")/.." && pwd)
CACHE=${MEMBRANE_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/membrane}
SRC="" LINK="" KSPACE=OFF JOBS=$(nproc) BARE=0 NATIVE=0
while [ $# -gt 0 ]; do
  case $1 in
    --source) SRC=$2; shift 2 ;;
    --link) LINK=$2; shift 2 ;;
    --kspace) KSPACE=$2; shift 2 ;;
    --jobs) JOBS=$2; shift 2 ;;
    --bare) BARE=1; shift ;;
    --native) NATIVE=1; shift ;;
    *) echo "lammps-build: ERROR: unknown argument $1" >&2; exit 2 ;;
  esac
done
[ -n "$SRC" ] && [ -f "$SRC/src/version.h" ] && [ -f "$SRC/cmake/CMakeLists.txt" ] \
  || { echo "lammps-build: ERROR: --source '$SRC' is not a LAMMPS source tree (no src/version.h, cmake/CMakeLists.txt)" >&2; exit 2; }
[ -n "$LINK" ] || { echo "lammps-build: ERROR: --link DIR missing" >&2; exit 2; }
SRC=$(cd "$SRC" && pwd)
command -v ccache >/dev/null || { echo "lammps-build: ERROR: ccache not found (apt-get install ccache)" >&2; exit 2; }

# every option that goes into the LAMMPS build; part of the key
OPTS=(-D CMAKE_BUILD_TYPE=Release -D BUILD_SHARED_LIBS=ON -D BUILD_MPI=ON -D BUILD_OMP=ON
      -D LAMMPS_EXCEPTIONS=ON -D BUILD_TOOLS=OFF -D DOWNLOAD_POTENTIALS=OFF
      -D PKG_GRANULAR=ON -D PKG_MOLECULE=ON -D PKG_PLUGIN=ON -D PKG_OPENMP=ON
      -D WITH_PNG=ON -D WITH_JPEG=ON -D WITH_FFMPEG=OFF -D WITH_GZIP=ON)
if [ "$KSPACE" = ON ]; then OPTS+=(-D PKG_KSPACE=ON -D FFT=FFTW3); else OPTS+=(-D PKG_KSPACE=OFF); fi
if [ "$NATIVE" = 1 ]; then
  MARCH=$(c++ -march=native -Q --help=target 2>/dev/null | sed -n 's/^[[:space:]]*-march=[[:space:]]*\([^[:space:]]*\).*/\1/p' | head -1)
  [ -n "$MARCH" ] || { echo "lammps-build: ERROR: --native: the compiler does not say what -march=native is" >&2; exit 2; }
  OPTS+=(-D CMAKE_CXX_FLAGS=-march=native -D CMAKE_C_FLAGS=-march=native)
fi

if [ "$BARE" = 1 ]; then
  PKGFILES=cmake/membrane-in-lammps.cmake
  PKGHASH=bare-$(cd "$HERE" && cat $PKGFILES | sha256sum | cut -c1-12)
else
  # only the sources that go into liblammps (not the plugin, Install.sh, docs)
  PKGFILES=$(cd "$HERE" && ls src/MEMBRANE/*.cpp src/MEMBRANE/*.h cmake/membrane-in-lammps.cmake \
             | grep -v membraneplugin | LC_ALL=C sort)
  PKGHASH=pkg-$(cd "$HERE" && cat $PKGFILES | sha256sum | cut -c1-12)
fi
LMPVER=$(sed -n 's/^#define LAMMPS_VERSION "\(.*\)"/\1/p' "$SRC/src/version.h" | tr -d ' ')
# the source's marker (tools/fetch-lammps.sh) carries the applied patches
# (and, with --native, the CPU it resolves to: a cache moved to another CPU
# builds again)
OPTHASH=$({ printf '%s\n' "${OPTS[@]}" "$SRC" "$(cat "$SRC/.membrane-verified" 2>/dev/null)" \
            "$(uname -m)" "$(c++ --version | head -1)"; [ -z "${MARCH:-}" ] || printf '%s\n' "$MARCH"; } \
          | sha256sum | cut -c1-8)
KEY="lammps-${LMPVER}-${OPTHASH}-${PKGHASH}"
BDIR=$CACHE/build/$KEY

export CCACHE_DIR=$CACHE/ccache CCACHE_BASEDIR=$CACHE CCACHE_NOHASHDIR=1
ccache --max-size=5G >/dev/null

# one build per key at a time: concurrent setups (several build dirs, CI)
# wait here for the first one and then reuse its result
mkdir -p "$CACHE/locks"
exec 9> "$CACHE/locks/$KEY.lock"
if ! flock -n 9; then
  echo "lammps-build: waiting for another build of $KEY" >&2
  flock 9
fi

if [ ! -f "$BDIR/.complete" ]; then
  echo "lammps-build: building $KEY in $BDIR" >&2
  mkdir -p "$BDIR/membrane"
  # the package and the include file live inside the keyed dir (see above)
  rm -rf "$BDIR/membrane/MEMBRANE"
  if [ "$BARE" = 1 ]; then mkdir -p "$BDIR/membrane/MEMBRANE"
  else mkdir -p "$BDIR/membrane/MEMBRANE"
    (cd "$HERE" && cp $(echo "$PKGFILES" | grep '^src/MEMBRANE/') "$BDIR/membrane/MEMBRANE/"); fi
  cp "$HERE/cmake/membrane-in-lammps.cmake" "$BDIR/membrane/"
  start=$(date +%s)
  (cd "$BDIR" && cmake -S "$SRC/cmake" -B . "${OPTS[@]}" \
      -D CMAKE_CXX_COMPILER_LAUNCHER=ccache -D CMAKE_C_COMPILER_LAUNCHER=ccache \
      -D CMAKE_PROJECT_lammps_INCLUDE="$BDIR/membrane/membrane-in-lammps.cmake" \
      -D MEMBRANE_PACKAGE_DIR="$BDIR/membrane/MEMBRANE" -D MEMBRANE_BARE=$BARE > cmake-configure.log 2>&1) \
    || { tail -40 "$BDIR/cmake-configure.log" >&2; echo "lammps-build: ERROR: LAMMPS configure failed ($BDIR/cmake-configure.log)" >&2; exit 1; }
  cmake --build "$BDIR" -j "$JOBS" > "$BDIR/build.log" 2>&1 \
    || { grep -E "error|Error" "$BDIR/build.log" | head -30 >&2; echo "lammps-build: ERROR: LAMMPS build failed ($BDIR/build.log)" >&2; exit 1; }
  echo "$(( $(date +%s) - start ))" > "$BDIR/build-seconds"
  touch "$BDIR/.complete"
  echo "lammps-build: built $KEY in $(cat "$BDIR/build-seconds") s" >&2
  # keep the MEMBRANE_KEEP_BUILDS (6) newest keyed builds; ccache keeps the
  # objects (ls fails when a kind has no build yet: not an error)
  KEEP=${MEMBRANE_KEEP_BUILDS:-6}
  { ls -1dt "$CACHE"/build/lammps-*-pkg-* 2>/dev/null || true; } | tail -n +$((KEEP + 1)) | xargs -r rm -rf
  { ls -1dt "$CACHE"/build/lammps-*-bare-* 2>/dev/null || true; } | tail -n +3 | xargs -r rm -rf
else
  echo "lammps-build: reusing $KEY" >&2
fi
touch "$BDIR/.complete"   # mark as recently used for the pruning above
mkdir -p "$LINK"
ln -sfn "$BDIR" "$LINK/lammps-build"
ln -sfn "$BDIR/lmp" "$LINK/lmp"
for f in "$BDIR"/liblammps.so*; do ln -sfn "$f" "$LINK/$(basename "$f")"; done
echo "$BDIR"
