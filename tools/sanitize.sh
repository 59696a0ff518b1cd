#!/usr/bin/env bash
# Sanitizer build mode: LAMMPS + MEMBRANE and the unit tests compiled with
# -fsanitize=address,undefined, in their own build directories, then the tests.
#
#   tools/sanitize.sh [build|test|all]      (default: all = build, then test)
#
# Environment:
#   MEMBRANE_SANITIZE_DIR   top-level build dir (default: build-sanitize)
#   MEMBRANE_SANITIZERS     -fsanitize= list (default: address,undefined)
#   MEMBRANE_JOBS           parallel compile jobs (default: 2)
#   MEMBRANE_TEST_AREAS     test areas to build (default: all)
#   MEMBRANE_SANITIZE_SCOPE package (default) | all  -- see below
#   SANITIZE_CTEST_ARGS     extra ctest arguments (e.g. "-R membrane")
#
# LAMMPS is built in $CACHE/build/sanitize-<scope>-<key> (key: scope,
# sanitizer list, compiler and the LAMMPS options of tools/lammps-build.sh),
# never in the keyed release builds; the package sources are copied into it
# when they changed, so a later call recompiles only what changed.  Scopes:
#   package  the MEMBRANE sources, the tests and the plugin are instrumented,
#            LAMMPS's own objects are the release ones (ccache hits: minutes);
#            the sanitizer runtime is linked into liblammps/lmp, so ASan's
#            allocator puts redzones around every heap block (LAMMPS's too)
#            and every access made by MEMBRANE code is checked, but accesses
#            made by LAMMPS's own code are not;
#   all      everything instrumented at -O1 -g: a full LAMMPS build without
#            ccache hits (~15-25 min of CPU on 2 cores, far more on a loaded
#            machine).
# Run it at low priority:  nice -n 10 bash tools/sanitize.sh > sanitize.log 2>&1 &
#
# Tests left out (they cannot run or add nothing under the sanitizers):
#   foundation_plugin_load      loads the plugin into an uninstrumented LAMMPS
#                               (not registered: no bare LAMMPS in this mode)
#   foundation_make_yes_membrane  builds LAMMPS with GNU make (no sanitizers)
#   label demo (triaxial_demo)  minutes of release run time, hours under ASan
#   label valgrind              valgrind cannot run an ASan binary
# Runtime settings: ASan halts at the first invalid access (the test fails);
# leak detection is off (Open MPI's and OpenMP's one-time allocations at exit
# would drown the report); UBSan reports and continues, and this script
# fails if any UBSan report names a MEMBRANE source or a test source.
# The summary is in $DIR/sanitize-summary.txt.
set -euo pipefail
HERE=$(cd "$(dirname "$0")/.." && pwd)
WHAT=${1:-all}
case $WHAT in build|test|all) ;; *) echo "usage: tools/sanitize.sh [build|test|all]" >&2; exit 2 ;; esac
CACHE=${MEMBRANE_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/membrane}
DIR=${MEMBRANE_SANITIZE_DIR:-$HERE/build-sanitize}
SAN=${MEMBRANE_SANITIZERS:-address,undefined}
JOBS=${MEMBRANE_JOBS:-2}
SCOPE=${MEMBRANE_SANITIZE_SCOPE:-package}
SANFLAGS="-fsanitize=$SAN -fno-omit-frame-pointer -g"
t0=$(date +%s)
stamp() { echo "sanitize: [$(( $(date +%s) - t0 )) s] $*"; }

SRC=$("$HERE/tools/fetch-lammps.sh")
OPTS=$(sed -n '/^OPTS=(/,/)/p' "$HERE/tools/lammps-build.sh" | tr -d '()' | sed 's/^OPTS=//')
if [ "$SCOPE" = all ]; then
  # everything instrumented, at -O1 -g (a full LAMMPS build: no ccache hits)
  OPTS=$(echo "$OPTS" | sed 's/CMAKE_BUILD_TYPE=Release/CMAKE_BUILD_TYPE=RelWithDebInfo/')
  OPTS="$OPTS -D CMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1\ -g\ -DNDEBUG -D CMAKE_C_FLAGS_RELWITHDEBINFO=-O1\ -g\ -DNDEBUG"
  OPTS="$OPTS -D CMAKE_CXX_FLAGS=-fsanitize=$SAN\ -fno-omit-frame-pointer\ -g -D CMAKE_C_FLAGS=-fsanitize=$SAN\ -fno-omit-frame-pointer\ -g"
elif [ "$SCOPE" != package ]; then
  echo "sanitize: MEMBRANE_SANITIZE_SCOPE must be package or all" >&2; exit 2
fi
KEY=$(printf '%s\n' "$SCOPE" "$SAN" $OPTS "$SRC" "$(c++ --version | head -1)" | sha256sum | cut -c1-10)
LBD=$CACHE/build/sanitize-$SCOPE-$KEY
export CCACHE_DIR=$CACHE/ccache CCACHE_BASEDIR=$CACHE CCACHE_NOHASHDIR=1

if [ "$WHAT" != test ]; then
  stamp "LAMMPS + MEMBRANE (sanitizers: $SCOPE) in $LBD"
  mkdir -p "$LBD/membrane/MEMBRANE"
  exec 9> "$LBD/.lock"
  flock 9
  # a snapshot of the package sources (not symlinks: a source edited while
  # make runs could leave objects compiled against an older header with a
  # newer time stamp); only changed files are copied, so make rebuilds what
  # depends on them
  find "$LBD/membrane/MEMBRANE" -maxdepth 1 -type l -delete
  for f in "$HERE"/src/MEMBRANE/*.cpp "$HERE"/src/MEMBRANE/*.h; do
    case $(basename "$f") in membraneplugin.cpp) continue ;; esac
    cmp -s "$f" "$LBD/membrane/MEMBRANE/$(basename "$f")" || cp "$f" "$LBD/membrane/MEMBRANE/"
  done
  for f in "$LBD"/membrane/MEMBRANE/*; do
    [ -e "$HERE/src/MEMBRANE/$(basename "$f")" ] || rm -f "$f"
  done
  cp "$HERE/cmake/membrane-in-lammps.cmake" "$LBD/membrane/"
  # the package's hook, then (deferred, after it) the sanitizer flags on the
  # package's sources and the sanitizer runtime on the lammps target (and so on lmp)
  cat > "$LBD/membrane/sanitize-hook.cmake" <<HOOK
include(\${CMAKE_CURRENT_LIST_DIR}/membrane-in-lammps.cmake)
function(membrane_sanitize_attach)
  if(NOT "$SCOPE" STREQUAL "package")
    return()
  endif()
  file(GLOB _s \${MEMBRANE_PACKAGE_DIR}/[^.]*.cpp)
  set_source_files_properties(\${_s} PROPERTIES COMPILE_OPTIONS "-fsanitize=$SAN;-fno-omit-frame-pointer;-g")
  target_link_options(lammps PUBLIC "-fsanitize=$SAN")
  message(STATUS "MEMBRANE: -fsanitize=$SAN on the package sources")
endfunction()
cmake_language(DEFER CALL membrane_sanitize_attach)
HOOK
  if [ ! -f "$LBD/CMakeCache.txt" ]; then
    # shellcheck disable=SC2086
    (cd "$LBD" && eval cmake -S "$SRC/cmake" -B . $OPTS -D PKG_KSPACE=OFF \
        -D CMAKE_EXE_LINKER_FLAGS=-fsanitize=$SAN -D CMAKE_SHARED_LINKER_FLAGS=-fsanitize=$SAN \
        -D CMAKE_CXX_COMPILER_LAUNCHER=ccache -D CMAKE_C_COMPILER_LAUNCHER=ccache \
        -D CMAKE_PROJECT_lammps_INCLUDE="$LBD/membrane/sanitize-hook.cmake" \
        -D MEMBRANE_PACKAGE_DIR="$LBD/membrane/MEMBRANE" > cmake-configure.log 2>&1) \
      || { tail -30 "$LBD/cmake-configure.log" >&2; exit 1; }
  fi
  cmake --build "$LBD" -j "$JOBS" > "$LBD/build.log" 2>&1 \
    || { grep -B2 -A8 -E "error|Error" "$LBD/build.log" | head -60 >&2; echo "sanitize: LAMMPS build failed ($LBD/build.log)" >&2; exit 1; }
  flock -u 9
  stamp "LAMMPS built"

  # the project (tests, plugin) against it, with the same flags
  # shellcheck disable=SC2086
  cmake -S "$HERE" -B "$DIR" -D MEMBRANE_LAMMPS_BUILD="$LBD" -D MEMBRANE_SANITIZE="$SAN" \
      -D CMAKE_BUILD_TYPE=RelWithDebInfo -D CMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" \
      -D CMAKE_CXX_FLAGS="$SANFLAGS" -D CMAKE_C_FLAGS="$SANFLAGS" \
      -D CMAKE_EXE_LINKER_FLAGS="-fsanitize=$SAN" -D CMAKE_SHARED_LINKER_FLAGS="-fsanitize=$SAN" \
      -D CMAKE_MODULE_LINKER_FLAGS="-fsanitize=$SAN" -D CMAKE_CXX_COMPILER_LAUNCHER=ccache \
      -D MEMBRANE_TEST_AREAS="${MEMBRANE_TEST_AREAS:-}" > "$LBD/project-configure.log"
  cmake --build "$DIR" -j "$JOBS" > "$DIR/build.log" 2>&1 \
    || { grep -B2 -A8 -E "error|Error" "$DIR/build.log" | head -60 >&2; echo "sanitize: test build failed ($DIR/build.log)" >&2; exit 1; }
  stamp "tests built in $DIR"
fi

if [ "$WHAT" != build ]; then
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:halt_on_error=1:abort_on_error=0:detect_stack_use_after_return=0}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=0}
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
  export OMPI_MCA_hwloc_base_binding_policy=none
  LOG=$DIR/sanitize-ctest.log
  stamp "running the tests (ASAN_OPTIONS=$ASAN_OPTIONS UBSAN_OPTIONS=$UBSAN_OPTIONS)"
  rc=0
  # shellcheck disable=SC2086
  ctest --test-dir "$DIR" -j1 -V -LE "demo|valgrind" -E "foundation_make_yes_membrane|foundation_plugin_load" \
      --timeout 3000 ${SANITIZE_CTEST_ARGS:-} > "$LOG" 2>&1 || rc=$?
  {
    echo "sanitize: -fsanitize=$SAN, LAMMPS $LBD, tests $DIR, $(date -u +%FT%TZ), commit $(git -C "$HERE" rev-parse --short HEAD)"
    grep -E "tests passed|tests failed|Total Test time" "$LOG" || true
    grep -E "^\s*[0-9]+ - .*\((Failed|Timeout|SEGFAULT|Subprocess aborted|Child aborted|Exception)" "$LOG" || true
    echo "AddressSanitizer reports: $(grep -c 'ERROR: AddressSanitizer' "$LOG" || true)"
    echo "UBSan reports (all):       $(grep -c 'runtime error:' "$LOG" || true)"
    echo "UBSan reports by file (unique):"
    grep -o '[^ ]*\.\(cpp\|h\):[0-9]*:[0-9]*: runtime error: .*' "$LOG" | sed 's|^.*/\(src\|unittest\)/|\1/|' \
        | sort | uniq -c | sort -rn || true
  } > "$DIR/sanitize-summary.txt"
  cat "$DIR/sanitize-summary.txt"
  own=$(grep -o '[^ ]*\.\(cpp\|h\):[0-9]*:[0-9]*: runtime error:' "$LOG" | grep -c -E 'MEMBRANE/|/unittest/(contact|membrane|platen|triaxial|hardening|foundation)/' || true)
  stamp "done: ctest exit $rc, UBSan reports in MEMBRANE or test sources: $own"
  [ "$rc" -eq 0 ] && [ "$own" -eq 0 ] || exit 1
fi
