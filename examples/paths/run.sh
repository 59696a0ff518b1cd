#!/bin/bash
# One confinement path of the triaxial test (examples/triaxial/in.path),
# strain controlled by the upper platen as the paper's run (c):
#   bash examples/paths/run.sh PATH [SCALE] [/path/to/lmp]
# PATH strain | undrained | meanp | custom (sigma_3 from the formula in
# S3FORMULA, in.path) | stress (sigma_3 constant, the platen
# force-controlled: a ramp of sigma_1, in.run -var load stress, until the
# platen runs away) | cyclic (the same ramp to 1.5 sigma0, then 5 cycles
# down to sigma0 and up again; in.run -var chi, clo, ncyc) | cyclic-strain
# (strain-controlled: up to ehi, 5 cycles down to elo and up again, then on
# to STRAIN; in.run -var cycle strain, ehi, elo, ncyc; a line of
# path.run_c.dat every NPRINT = 40 steps); SCALE demo
# (default) | small | paper.
# The paths of a scale share one prepared sample (out-prep-SCALE/, made on
# the first call); each path's outputs go to out-PATH-SCALE/: path.run_c.dat
# (strain, sigma_1, sigma_3, p, q, du, eps_v, V), curve.run_c.dat, logs.
# Environment: STRAIN (final axial strain, 0.10), NP (ranks, 2), BASE (the
# folder of out-prep-SCALE and out-PATH-SCALE, default this one), SIGMA_C
# (another confining pressure in Pa for the preparation and the run: the
# folders get -sSIGMA_C; envelope.py fits the Mohr-Coulomb envelope of such
# a family), RUNVARS and PREPVARS (more in.run and in.prepare options, e.g.
# "-var ncyc 10", "-var mu_prep 0.3" for a looser sample: give such a sample
# its own BASE), NGRAINS, DIST, PSD (your own grains: examples/triaxial/gen.sh),
# and those of
# examples/triaxial/run.sh (DT: 3e-6, 2e-6 for undrained; TSHARE, SEED, PY);
# RAMP (meanp: the strain over which the platen's velocity ramps up, 0.015).
# Plots: plot_paths.py.
set -e
p=${1:?usage: run.sh strain|undrained|meanp|custom|stress|cyclic|cyclic-strain [scale] [lmp]}
scale=${2:-demo}
here=$(cd "$(dirname "$0")" && pwd)
lmp=${3:-$here/../../build/lmp}
case $p in
  strain) pv="-var path $p" ;;
  # the servo cannot follow the stiff first rise of sigma_1 at the platen's
  # full speed: its velocity ramps up over RAMP of strain
  # (doc/triaxial_paths.rst, the servo)
  meanp) pv="-var path $p -var start ramp -var ramp ${RAMP:-0.015}" ;;
  # the undrained servo's gain (scale.*) needs the smaller time step past
  # 20 times sigma_c (doc/triaxial_paths.rst, The gains per scale)
  undrained) pv="-var path $p"; export DT=${DT:-2e-6} ;;
  custom) pv="-var path custom -var s3formula ${S3FORMULA:?path custom needs S3FORMULA, an equal-style formula of sigma_3 without spaces}" ;;
  stress) pv="-var load stress" ;;
  cyclic) pv="-var load cyclic" ;;
  # a cycle of the default bounds is 9,000 steps at dt 3e-6: a curve line
  # every 40 steps (not 200) resolves its turning points
  cyclic-strain) pv="-var load cyclic -var cycle strain -var nprint ${NPRINT:-40}" ;;
  *) echo "run.sh: PATH must be strain, undrained, meanp, custom, stress, cyclic or cyclic-strain, not $p"; exit 1 ;;
esac
base=${BASE:-$here}
mkdir -p "$base"
tag=$scale${SIGMA_C:+-s$SIGMA_C}
sc=${SIGMA_C:+-var sigma_c $SIGMA_C}
prep=$base/out-prep-$tag
if [ ! -f "$prep/prep.restart" ]; then
  OUT=$prep STRAIN=0 RUNS=c PREPVARS="$sc ${PREPVARS:-}" bash "$here/../triaxial/run.sh" $scale "$lmp" > "$prep.log" 2>&1 \
    || { tail -5 "$prep.log"; exit 1; }
fi
out=$base/out-$p-$tag
mkdir -p "$out"
cp "$prep"/prep.restart "$prep"/prep.vars "$out/"
OUT=$out RUNS=c STRAIN=${STRAIN:-0.10} RUNVARS="$pv $sc ${RUNVARS:-}" bash "$here/../triaxial/run.sh" $scale "$lmp"
