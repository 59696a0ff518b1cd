#!/bin/bash
# A/B harness for the pair loop (issue 3): builds one variant of
# pair gran/fazekas/history as a plugin under its own style name, so that
# several variants and LAMMPS's gran/hertz/history run in ONE process,
# interleaved (timings on this shared machine scatter by +-20 % between
# processes and segments; only interleaved medians over many segments tell
# 5 % apart).
#   [AB_FLAGS="-O3 ..."] bench/contact/ab/build_variant.sh TAG SRCDIR [OUTDIR]
# SRCDIR holds pair_gran_fazekas_history.{h,cpp}, membrane_contact.h and
# membrane_compile.h (a copy of src/MEMBRANE with the change to try); the
# plugin OUTDIR/ab_TAG.so (default bench/build/ab) registers
# pair_style gran/TAG/history.  Compiled with the flags of membraneplugin.so.
set -euo pipefail
T=$1; S=$(cd "$2" && pwd); HERE=$(cd "$(dirname "$0")" && pwd); ROOT=$(cd "$HERE/../../.." && pwd)
OUT=${3:-$ROOT/bench/build/ab}; mkdir -p "$OUT"; OUT=$(cd "$OUT" && pwd)
L=${LAMMPS_SRC:-${MEMBRANE_CACHE:-$HOME/.cache/membrane}/lammps-4Feb2025/src}
D=$OUT/src.$T; rm -rf "$D"; mkdir -p "$D"
cp "$S"/pair_gran_fazekas_history.{h,cpp} "$S"/membrane_contact.h "$S"/membrane_compile.h "$D"/
cd "$D"
C=PairGranFazekasHistory_$T
sed -i "s/PairGranFazekasHistory\b/$C/g; s/LMP_PAIR_GRAN_FAZEKAS_HISTORY_H/LMP_PAIR_AB_$T/; s#PairStyle(gran/fazekas/history,#PairStyle(gran/$T/history,#" pair_gran_fazekas_history.{h,cpp}
cat > plug.cpp <<EOT
#include "lammpsplugin.h"
#include "version.h"
#include "pair_gran_fazekas_history.h"
using namespace LAMMPS_NS;
static Pair *creator(LAMMPS *lmp) { return new $C(lmp); }
extern "C" __attribute__((visibility("default"))) void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  lammpsplugin_t p;
  p.version = LAMMPS_VERSION; p.style = "pair"; p.name = "gran/$T/history";
  p.info = "A/B variant"; p.author = "MEMBRANE developers";
  p.creator.v1 = (lammpsplugin_factory1 *) &creator; p.handle = handle;
  (*(lammpsplugin_regfunc) regfunc)(&p, lmp);
}
EOT
MPI=$(mpicxx --showme:incdirs 2>/dev/null | sed 's/\([^ ]*\)/-I\1/g')
g++ ${AB_FLAGS:--O3} -DNDEBUG -fPIC -fvisibility=hidden -fvisibility-inlines-hidden -std=gnu++17 -DLAMMPS_SMALLBIG \
  -DLMP_PLUGIN_MEMBRANE -DOMPI_SKIP_MPICXX -DMPICH_SKIP_MPICXX -I"$L" -I"$L/GRANULAR" -I"$L/MOLECULE" \
  -I"$L/OPENMP" -I. $MPI -shared -o "$OUT/ab_$T.so" plug.cpp pair_gran_fazekas_history.cpp
echo "$OUT/ab_$T.so: pair_style gran/$T/history"
