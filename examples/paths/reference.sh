#!/bin/bash
# Makes (or remakes) a committed reference folder of examples/paths:
#   bash examples/paths/reference.sh NAME PATH [SCALE] [lmp]
# runs `run.sh PATH SCALE` in a scratch BASE (REFBASE, default
# /tmp/membrane-ref-NAME; its prepared sample is reused when present) with the
# caller's environment (STRAIN, SIGMA_C, SEED, RUNVARS, PREPVARS, DT, ...) and
# copies path.run_c.dat, the run's log (logs/log.run_c.gz), prep.vars and
# summary.json (plot_paths.summary, with the cycles of the cyclic paths,
# plot_paths.cycles, the commit of the tree, and the command with its environment) into
# examples/paths/reference-NAME/.
set -e
name=${1:?usage: reference.sh NAME PATH [SCALE] [lmp]}
p=${2:?usage: reference.sh NAME PATH [SCALE] [lmp]}
scale=${3:-demo}
here=$(cd "$(dirname "$0")" && pwd)
base=${REFBASE:-/tmp/membrane-ref-$name}
env_used=""
for v in STRAIN SIGMA_C SEED RUNVARS PREPVARS DT NP S3FORMULA TSHARE RAMP; do
  [ -n "${!v:-}" ] && env_used="$env_used $v=\"${!v}\""
done
out=$base/out-$p-$scale${SIGMA_C:+-s$SIGMA_C}    # run.sh's folder
rm -rf "$out"    # a fresh run, not the continuation of one
start=$(date +%s)
BASE=$base bash "$here/run.sh" "$p" "$scale" ${4:-} > "$base.log" 2>&1 || { tail -20 "$base.log"; exit 1; }
secs=$(( $(date +%s) - start ))
ref=$here/reference-$name
mkdir -p "$ref/logs"
cp "$out/path.run_c.dat" "$out/prep.vars" "$ref/"
gzip -c "$out/log.run_c" > "$ref/logs/log.run_c.gz"
commit="$(git -C "$here" rev-parse --short HEAD)$(git -C "$here" diff --quiet HEAD -- . ../triaxial ../../src ':!*.md' ':!reference-*' || echo ' (with uncommitted changes)')"
cpu=$(grep -m1 "model name" /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')
/usr/bin/python3 - "$ref" "$commit" "${env_used# } bash examples/paths/run.sh $p $scale" "$secs" "$cpu" << 'EOF'
import json, os, sys
sys.path.insert(0, os.path.dirname(sys.argv[1]))
from plot_paths import read_path, summary, cycles
ref, commit, command, secs, cpu = sys.argv[1:6]
d = read_path(ref)
s = summary(d)
if "run.sh cyclic" in command:
    s["cycles"] = cycles(d)    # strain_cycles() for cycle strain
s.update({"commit": commit, "command": command, "wall_s": int(secs), "cpu": cpu})
json.dump(s, open(os.path.join(ref, "summary.json"), "w"), indent=1)
print(json.dumps(s, indent=1))
EOF
