#!/bin/bash
# Builds the pair_bench command plugin (pair_bench.cpp) into OUTDIR
# (default bench/build/ab) with the flags of build_variant.sh.
#   bench/contact/ab/pair_bench.sh [OUTDIR]
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd); ROOT=$(cd "$HERE/../../.." && pwd)
OUT=${1:-$ROOT/bench/build/ab}; mkdir -p "$OUT"; OUT=$(cd "$OUT" && pwd)
L=${LAMMPS_SRC:-${MEMBRANE_CACHE:-$HOME/.cache/membrane}/lammps-4Feb2025/src}
MPI=$(mpicxx --showme:incdirs 2>/dev/null | sed 's/\([^ ]*\)/-I\1/g')
g++ -O2 -DNDEBUG -fPIC -fvisibility=hidden -std=gnu++17 -DLAMMPS_SMALLBIG -DOMPI_SKIP_MPICXX \
  -DMPICH_SKIP_MPICXX -I"$L" $MPI -shared -o "$OUT/pair_bench.so" "$HERE/pair_bench.cpp"
echo "$OUT/pair_bench.so: command pair_bench"
