#!/bin/bash
# Triaxial test of Fazekas et al. with the MEMBRANE package.
#   bash examples/triaxial/run.sh demo  [/path/to/lmp]   preparation + run (c) to 10 %
#   bash examples/triaxial/run.sh small [/path/to/lmp]   preparation + runs a-d to 25 %
#   bash examples/triaxial/run.sh paper [/path/to/lmp]   preparation + runs a-d to 25 %
# Environment: NP (MPI ranks, 2), PY (python with numpy+matplotlib, /usr/bin/python3),
# RUNS (override the list of runs), STRAIN (override the final strain),
# OUT (output folder, default examples/triaxial/out-<scale>), SEED (the grains'
# random placement, tools/triaxial_sample.py, default 20051), DT and TSHARE
# (time step and tshare of the runs, default 3e-6 and 3: within 0.5 % of the
# dt -> 0 curve, bench/accuracy; the preparation keeps the paper's 1e-6 and
# the two-body dashpot), RUNVARS and PREPVARS (more -var options of in.run
# and in.prepare, e.g. "-var path undrained", "-var sigma_c 1000":
# examples/paths).  Fails when a log says that a restart's per-atom
# data of a fix went unused (a contact history not read back).
# Outputs in examples/triaxial/out-<scale>/; the plots and analysis.json at the end.
# Started again it goes on: the preparation from out-<scale>/prep.stage, each run
# from its restart (delete out-<scale>/ to start over), with the options that
# made it (DT, TSHARE, RUNVARS, kept in options.run_<r>; others are an ERROR).
# LAMMPS runs copies of the inputs made at the start (out-<scale>/frozen/run-<date>/,
# freeze.sh): editing in.run while it runs changes the next launch, not this one.
# For runs of hours in the background (niced, numbered logs) use background.sh.
set -e
scale=${1:-demo}
lmp=${2:-$(cd "$(dirname "$0")/../.." && pwd)/build/lmp}
# the jobs run in another folder: a relative path to LAMMPS made absolute
case $lmp in /*) ;; */*) lmp=$(cd "$(dirname "$lmp")" && pwd)/$(basename "$lmp") ;; esac
here=$(cd "$(dirname "$0")" && pwd)
NP=${NP:-2}
PY=${PY:-/usr/bin/python3}
case $scale in
  demo)  runs=${RUNS:-c};       strain=${STRAIN:-0.10}; extra="" ;;
  small) runs=${RUNS:-a b c d}; strain=${STRAIN:-0.25}; extra="" ;;
  paper) runs=${RUNS:-a b c d}; strain=${STRAIN:-0.25}; extra="" ;;
  *) echo "scale must be demo, small or paper"; exit 1 ;;
esac
export OMPI_ALLOW_RUN_AS_ROOT=${OMPI_ALLOW_RUN_AS_ROOT:-1} OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=${OMPI_ALLOW_RUN_AS_ROOT_CONFIRM:-1}
# Open MPI binds the ranks of each mpirun -np 1|2 to cores 0 (and 1): jobs
# started side by side would share core 0 (two 1-rank runs: half a core each)
export OMPI_MCA_hwloc_base_binding_policy=${OMPI_MCA_hwloc_base_binding_policy:-none}
out=${OUT:-$here/out-$scale}
mkdir -p "$out"
out=$(cd "$out" && pwd)
cd "$here"
t0=$(date +%s)
SEED=${SEED:-20051} bash gen.sh $scale $PY "$out"
frozen=$(bash freeze.sh "$out" $scale run-$(date +%Y%m%d-%H%M%S))
if [ ! -f "$out/prep.restart" ]; then
  (cd "$frozen" && mpirun -np $NP "$lmp" -var scale $scale -var out "$out" -var pdir "$frozen" $extra ${PREPVARS} \
      -in in.prepare -log "$out/log.prepare" > "$out/screen.prepare") \
    || { grep -h "ERROR" "$out/log.prepare" "$out/screen.prepare" | tail -3; exit 1; }
fi
grep '^PREP' "$out/log.prepare" || true
t1=$(date +%s)
for r in $runs; do
  # a run goes on from its restart only with the options that made it (the
  # final strain may grow): others would continue it silently as another test
  opts="-var dt ${DT:-3e-6} -var tshare ${TSHARE:-3} ${RUNVARS}"
  if [ -f "$out/restart.run_$r" ]; then
    if [ -f "$out/options.run_$r" ] && [ "$(cat "$out/options.run_$r")" != "$opts" ]; then
      echo "ERROR: run.sh: $out/restart.run_$r was made with the options '$(cat "$out/options.run_$r")', not '$opts': remove it (or the folder) for a fresh run"
      exit 1
    fi
    echo "run.sh: run $r continues from $out/restart.run_$r"
  else
    echo "$opts" > "$out/options.run_$r"
  fi
  (cd "$frozen" && mpirun -np $NP "$lmp" -var scale $scale -var out "$out" -var pdir "$frozen" -var run $r \
      -var strain_max $strain $opts \
      -in in.run -log "$out/log.run_$r" > "$out/screen.run_$r")
  grep '^RUN' "$out/log.run_$r" | head -2
  grep '^PROGRESS' "$out/log.run_$r" | tail -1
done
if grep -l "Unused restart file" "$out"/log.* "$out"/screen.* 2>/dev/null; then
  echo "ERROR: run.sh: a restart's per-atom fix data went unused (contact history lost):"
  grep -h -A1 "Unused restart file" "$out"/log.* | head -6
  exit 1
fi
t2=$(date +%s)
$PY "$here/../../tools/triaxial_analysis.py" "$out" > "$out/analysis.txt"
echo "wall time: preparation $((t1-t0)) s, runs $((t2-t1)) s, total $(( $(date +%s)-t0 )) s"
echo "plots: $out/stress.png volumetric.png tilt.png section_*.png; numbers: $out/analysis.json"
