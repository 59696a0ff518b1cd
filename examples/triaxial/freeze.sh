#!/bin/bash
# Copies the inputs of a triaxial launch (in.prepare, in.run and the files
# they include: in.curve, in.path, in.seal, in.tshare, in.pair, in.save, in.guard, in.energy, scale.<scale>, the parameter
# file) into OUT/frozen/LAUNCH/ and prints that folder.  LAMMPS reads its
# input file again at every "jump SELF", and a resumed stage includes in.seal
# again: a job that runs from the copies is not reached by an edit of the
# inputs while it runs.  Used by run.sh and background.sh.
#   bash freeze.sh OUT SCALE LAUNCH
set -e
here=$(cd "$(dirname "$0")" && pwd)
frozen=$1/frozen/$3
mkdir -p "$frozen"
cd "$here"
cp in.prepare in.run in.curve in.path in.seal in.tshare in.pair in.save "scale.$2" ../../potentials/fazekas2005.params "$frozen/"
for f in in.guard in.energy; do [ -f "$f" ] && cp "$f" "$frozen/"; done
echo "$frozen"
