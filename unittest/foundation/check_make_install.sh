#!/usr/bin/env bash
# usage: check_make_install.sh LAMMPS_SRC PACKAGE_DIR
# The GNU make route: copy LAMMPS's src/ to a scratch dir, drop MEMBRANE in,
# `make yes-membrane` without GRANULAR installs only the bond and pressure
# styles; with GRANULAR and OPENMP all styles; `make no-membrane` removes them.
set -eu
src=$1 pkg=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cp -r "$src/src" "$tmp/src"; rm -rf "$tmp/src/MEMBRANE"; cp -r "$pkg" "$tmp/src/MEMBRANE"
cd "$tmp/src"
fail=0
has() { [ -e "$1" ] || { echo "FAIL: $1 not installed ($2)"; fail=1; }; }
hasnot() { [ ! -e "$1" ] || { echo "FAIL: $1 installed ($2)"; fail=1; }; }
make -s yes-molecule yes-membrane > /dev/null
has bond_membrane.cpp "without GRANULAR"; has fix_membrane_pressure.cpp "without GRANULAR"
hasnot pair_gran_fazekas_history.cpp "without GRANULAR"; hasnot fix_platen.cpp "without GRANULAR"
hasnot membraneplugin.cpp "plugin file"
make -s no-membrane > /dev/null
make -s yes-granular yes-openmp yes-membrane > /dev/null
for f in pair_gran_fazekas_history.cpp gran_sub_mod_fazekas.h fix_platen.cpp pair_gran_fazekas_history_omp.cpp bond_membrane.h; do
  has $f "with GRANULAR and OPENMP"
done
make -s no-membrane > /dev/null
hasnot pair_gran_fazekas_history.cpp "after no-membrane"; hasnot bond_membrane.cpp "after no-membrane"
[ $fail = 0 ] && echo "ok: make yes-membrane/no-membrane install the right files"
exit $fail
