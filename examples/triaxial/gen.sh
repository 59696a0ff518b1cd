#!/bin/bash
# Writes the initial data files of a scale into out-$scale/ (used by run.sh):
#   bash gen.sh demo|small|paper [python] [output folder, default out-$scale]
# Environment: SEED (the grains' placement, default 20051)
set -e
scale=${1:-demo}
py=${2:-/usr/bin/python3}
here=$(cd "$(dirname "$0")" && pwd)
tools=$here/../../tools
out=${3:-$here/out-$scale}
mkdir -p "$out"
s=$(awk '$2=="s"{print $4}' "$here/scale.$scale")
N=$(awk '$2=="Ngrains"{print $4}' "$here/scale.$scale")
read Rc Rm Hnom Hc B Z1 <<< $(awk -v s=$s 'BEGIN{Rc=10.5e-3*s; Rm=Rc+0.5e-3; H=46e-3*s;
  printf "%.10g %.10g %.10g %.10g %.10g %.10g\n", Rc, Rm, H, 3*H, 1.6*Rm+1e-3, 3*H+1e-3}')
box="-$B,$B,-$B,$B,-1e-3,$Z1"
if [ ! -f "$out/data.grains" ]; then
  $py "$tools/triaxial_sample.py" --grains $N --radius $Rc --height $Hc --box=$box \
      --seed ${SEED:-20051} -o "$out/data.grains"
fi
if [ ! -f "$out/data.membrane" ]; then
  $py "$tools/membrane_lattice.py" --radius $Rm --height $Hnom --grains-types 1 --box=$box \
      --info -o "$out/data.membrane"
fi
