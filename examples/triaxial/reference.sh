#!/bin/bash
# Copies the outputs of a scale worth committing into reference-<scale>/:
#   bash examples/triaxial/reference.sh small "the exact command that made them"
# curves, prep.vars, plots, analysis.json/txt, and summary.txt (the command,
# the PREP lines of the preparation, the RUN/PROGRESS lines of every run and
# background.log when there is one) and the LAMMPS logs, gzipped, in logs/.
# Dumps and restarts stay in out-<scale>/.  Environment: OUT (default
# out-<scale>), REF (default reference-<scale>).
set -e
scale=${1:?scale}
cmd=${2:-"(command not given)"}
here=$(cd "$(dirname "$0")" && pwd)
out=${OUT:-$here/out-$scale}
ref=${REF:-$here/reference-$scale}
mkdir -p "$ref/logs"
for l in "$out"/log.prepare* "$out"/log.run_*; do
  [ -f "$l" ] && gzip -9 -c "$l" > "$ref/logs/$(basename "$l").gz"
done
for f in "$out"/curve.run_?.dat "$out"/prep.vars "$out"/*.png "$out"/analysis.json "$out"/analysis.txt \
         "$out"/background.log; do
  [ -f "$f" ] && cp "$f" "$ref/"
done
{
  echo "# $cmd"
  echo "# copied $(date -u '+%F %T') UTC by reference.sh; machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
  for l in "$out"/log.prepare "$out"/log.prepare.*; do
    [ -f "$l" ] || continue
    echo "## $(basename "$l")"
    grep '^PREP' "$l" | grep -v '^PREP stage\|^PREP progress' || true
    grep '^PREP progress' "$l" | tail -3 || true
    grep '^Total wall time' "$l" || true
  done
  for l in "$out"/log.run_?*; do
    [ -f "$l" ] || continue
    echo "## $(basename "$l")"
    grep '^RUN\|^PROGRESS' "$l" || true
    grep '^Total wall time' "$l" || true
  done
  for l in "$out"/screen.prepare.* "$out"/screen.run_?.*; do
    [ -f "$l" ] || continue
    echo "## last thermo lines of $(basename "$l") (the screen is written as it goes, the log in blocks)"
    grep -E '^ +[0-9]+ ' "$l" | tail -2 || true
  done
} > "$ref/summary.txt"
echo "reference-$scale: $(ls "$ref" | wc -l) files"
