#!/bin/bash
# Long triaxial runs in the background that continue from their restarts:
#   nohup bash examples/triaxial/background.sh paper /path/to/lmp "c d" 0.10 > /dev/null 2>&1 &
# Runs the preparation (in.prepare continues from out-<scale>/prep.stage and
# prep.s<N>.restart) until out-<scale>/prep.restart exists, then the runs in
# the order given (in.run continues from restart.run_<X>) to the strain given.
# Start it again after a kill or a reboot with the same command: it goes on
# where the restarts are.  Environment: NP (MPI ranks, 1), NICE (19),
# AFTER_PID (wait until that process has ended before starting: to chain
# onto a preparation already running), LMP_VARS (-var options for in.run,
# default "-var dt 3e-6 -var tshare 3" as run.sh; e.g. add "-var energy yes"),
# OUT (output folder, default out-<scale>), SEED (the grains' placement),
# PREP_VARS (-var options for in.prepare, e.g. "-var v_switch 1e-3").
# Each launch runs, from out-<scale>/frozen/<launch>/, copies of in.prepare,
# in.run, the files they include (in.seal, in.tshare, in.pair, in.guard, scale.<scale>) and the
# parameter file, frozen at the launch (LAMMPS rereads its input file at every
# "jump SELF" and a resumed stage includes in.seal again, so an edit of the
# inputs must not reach a running job) and writes numbered logs
# out-<scale>/log.prepare.<launch> and log.run_<X>.<launch>; the state of the
# whole chain is in out-<scale>/background.log.
set -e
scale=${1:-paper}
lmp=${2:-$(cd "$(dirname "$0")/../.." && pwd)/build/lmp}
# the jobs run in another folder: a relative path to LAMMPS made absolute
case $lmp in /*) ;; */*) lmp=$(cd "$(dirname "$lmp")" && pwd)/$(basename "$lmp") ;; esac
runs=${3:-c d}
strain=${4:-0.10}
NP=${NP:-1}
NICE=${NICE:-19}
here=$(cd "$(dirname "$0")" && pwd)
out=${OUT:-$here/out-$scale}
mkdir -p "$out"
out=$(cd "$out" && pwd)
LMP_VARS=${LMP_VARS:--var dt 3e-6 -var tshare 3}
export OMPI_ALLOW_RUN_AS_ROOT=${OMPI_ALLOW_RUN_AS_ROOT:-1} OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=${OMPI_ALLOW_RUN_AS_ROOT_CONFIRM:-1}
# Open MPI binds the ranks of each mpirun -np 1|2 to cores 0 (and 1): jobs
# started side by side would share core 0 (two 1-rank runs: half a core each)
export OMPI_MCA_hwloc_base_binding_policy=${OMPI_MCA_hwloc_base_binding_policy:-none}
cd "$here"
if [ -n "$AFTER_PID" ]; then
  echo "$(date '+%F %T') waiting for pid $AFTER_PID (pid $$)" >> "$out/background.log"
  while kill -0 "$AFTER_PID" 2>/dev/null; do sleep 30; done
fi
SEED=${SEED:-20051} bash gen.sh "$scale" /usr/bin/python3 "$out" > /dev/null
launch=$(date +%Y%m%d-%H%M%S)
frozen=$(bash freeze.sh "$out" "$scale" "$launch")
say() { echo "$(date '+%F %T') $*" >> "$out/background.log"; }
say "launch $launch: pid $$, lmp $lmp, NP $NP, nice $NICE, runs $runs to $strain"
if [ ! -f "$out/prep.restart" ]; then
  say "preparation: log.prepare.$launch"
  (cd "$frozen" && nice -n "$NICE" mpirun -np "$NP" "$lmp" -var scale "$scale" -var out "$out" \
      -var pdir "$frozen" ${PREP_VARS:-} -in in.prepare -log "$out/log.prepare.$launch" > "$out/screen.prepare.$launch" 2>&1) \
      || { say "preparation FAILED (rc $?)"; exit 1; }
  grep '^PREP' "$out/log.prepare.$launch" >> "$out/background.log" || true
fi
[ -f "$out/prep.restart" ] || { say "no prep.restart after the preparation"; exit 1; }
for r in $runs; do
  say "run $r: log.run_$r.$launch"
  (cd "$frozen" && nice -n "$NICE" mpirun -np "$NP" "$lmp" -var scale "$scale" -var out "$out" \
      -var pdir "$frozen" -var run "$r" -var strain_max "$strain" $LMP_VARS \
      -in in.run -log "$out/log.run_$r.$launch" > "$out/screen.run_$r.$launch" 2>&1) \
      || { say "run $r FAILED (rc $?)"; exit 1; }
  grep '^PROGRESS' "$out/log.run_$r.$launch" | tail -1 >> "$out/background.log" || true
done
say "chain done"
