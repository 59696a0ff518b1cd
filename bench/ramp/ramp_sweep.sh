#!/bin/bash
# The platen's start (in.run -var ramp): runs (a) u0 s and (c) 2 u0 s to
# STRAIN (0.01) from one prepared sample, for each ramp length, each in its
# own folder; then ramp_compare.py writes the comparison (JSON, PNG).
#   bash bench/ramp/ramp_sweep.sh PREPDIR OUTDIR [lmp]
# PREPDIR: a finished preparation (prep.restart, prep.vars) of scale SCALE
# (small); environment: RAMPS ("0 0.0005 0.001 0.002 0.004"), SCALE, STRAIN,
# NP (1), DT (3e-6), TSHARE (3).  ramp 0 is a one-step start (nramp = 1);
# the word affine in RAMPS runs in.run's default start (-var start affine:
# the sample given the velocity field of a uniform compression, no ramp),
# every number a ramp of that length (-var start ramp -var ramp R).
set -e
prep=$(cd "$1" && pwd)
mkdir -p "$2"; out=$(cd "$2" && pwd)
lmp=${3:-$(cd "$(dirname "$0")/../.." && pwd)/build/lmp}
here=$(cd "$(dirname "$0")" && pwd)
tri=$here/../../examples/triaxial
SCALE=${SCALE:-small}; STRAIN=${STRAIN:-0.01}; NP=${NP:-1}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_hwloc_base_binding_policy=none
frozen=$(bash "$tri/freeze.sh" "$out" "$SCALE" inputs)
for ramp in ${RAMPS:-0 0.0005 0.001 0.002 0.004}; do
  case $ramp in
    affine) d=$out/affine; startvars="-var start affine" ;;
    *) d=$out/ramp$ramp; startvars="-var start ramp -var ramp $ramp" ;;
  esac
  for run in a c; do
    mkdir -p "$d"
    cp "$prep/prep.restart" "$prep/prep.vars" "$d/"
    rm -f "$d/restart.run_$run" "$d/curve.run_$run.dat"
    (cd "$frozen" && mpirun -np "$NP" "$lmp" -var scale "$SCALE" -var out "$d" -var pdir "$frozen" \
        -var run $run -var strain_max "$STRAIN" $startvars -var dt "${DT:-3e-6}" \
        -var tshare "${TSHARE:-3}" -var dump_every 1000 -in in.run -log "$d/log.run_$run" > /dev/null)
    grep '^RUN' "$d/log.run_$run" | tail -1
  done
  rm -f "$d"/prep.restart "$d"/restart.run_*
done
/usr/bin/python3 "$here/ramp_compare.py" "$out" > "$out/ramp.txt"
cat "$out/ramp.txt"
