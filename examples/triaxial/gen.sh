#!/bin/bash
# Writes the initial data files of a scale into out-$scale/ (used by run.sh):
#   bash gen.sh demo|small|paper [python] [output folder, default out-$scale]
# Environment: SEED (the grains' placement, default 20051); your own grains:
# NGRAINS (their number, default the scale's), DIST (gauss: the paper's;
# uniform with DMIN, DMAX; psd with PSD, a file of diameter (m) and cumulative
# fraction, and PSD_BASIS mass (a sieve curve, default) or number):
# tools/triaxial_sample.py.  Give the inputs the same mean diameter
# (PREPVARS/RUNVARS "-var d_mean ...") for their derived numbers.
set -e
scale=${1:-demo}
py=${2:-/usr/bin/python3}
here=$(cd "$(dirname "$0")" && pwd)
tools=$here/../../tools
out=${3:-$here/out-$scale}
mkdir -p "$out"
s=$(awk '$2=="s"{print $4}' "$here/scale.$scale")
N=${NGRAINS:-$(awk '$2=="Ngrains"{print $4}' "$here/scale.$scale")}
read Rc Rm Hnom Hc B Z1 <<< $(awk -v s=$s 'BEGIN{Rc=10.5e-3*s; Rm=Rc+0.5e-3; H=46e-3*s;
  printf "%.10g %.10g %.10g %.10g %.10g %.10g\n", Rc, Rm, H, 3*H, 1.6*Rm+1e-3, 3*H+1e-3}')
box="-$B,$B,-$B,$B,-1e-3,$Z1"
if [ ! -f "$out/data.grains" ]; then
  $py "$tools/triaxial_sample.py" --grains $N --radius $Rc --height $Hc --box=$box \
      --seed ${SEED:-20051} --distribution ${DIST:-gauss} ${DMIN:+--dmin $DMIN} ${DMAX:+--dmax $DMAX} \
      ${PSD:+--psd "$PSD"} --psd-basis ${PSD_BASIS:-mass} -o "$out/data.grains"
fi
if [ ! -f "$out/data.membrane" ]; then
  $py "$tools/membrane_lattice.py" --radius $Rm --height $Hnom --grains-types 1 --box=$box \
      --info -o "$out/data.membrane"
fi
