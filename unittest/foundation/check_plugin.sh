#!/usr/bin/env bash
# usage: check_plugin.sh BARE_LMP PLUGIN DIR
# BARE_LMP is LAMMPS without MEMBRANE.  Passes when (1) it does not know
# the package's pair style by itself, (2) `plugin load` registers it, and
# (3) the input run with the plugin prints the same thermo output as the
# same input with the built-in style of build/lmp (MEMBRANE_BUILD_DIR).
set -u
bare=$1 plugin=$2 dir=$3
full=${MEMBRANE_BUILD_DIR:?}/lmp
# each binary must find its own liblammps through its RUNPATH
unset LD_LIBRARY_PATH
fail=0
if "$bare" -h | grep -qw "gran/fazekas/history"; then
  echo "FAIL: $bare already has gran/fazekas/history: not a LAMMPS without MEMBRANE"; fail=1
fi
out=$("$bare" -in "$dir/in.plugin" -var load 1 -var plugin "$plugin" -log none -nocite 2>&1)
echo "$out" | grep -q "pair style plugin gran/fazekas/history" \
  && echo "ok: plugin registered pair style gran/fazekas/history" \
  || { echo "FAIL: plugin list does not show gran/fazekas/history"; echo "$out" | tail -20; fail=1; }
ref=$("$full" -in "$dir/in.plugin" -var load 0 -log none -nocite 2>&1)
thermo() { sed -n '/^ *Step/,/^Loop time/p' | grep -E '^ +[0-9]+ ' ; }
a=$(echo "$out" | thermo) b=$(echo "$ref" | thermo)
if echo "$a" | grep -qi nan; then
  echo "FAIL: NaN in the thermo output"; fail=1
elif [ -n "$a" ] && [ "$a" = "$b" ] && [ "$(echo "$a" | wc -l)" -eq 5 ]; then
  echo "ok: plugin run equals built-in run (5 thermo lines)"
else
  echo "FAIL: plugin and built-in thermo output differ"; echo "plugin:"; echo "$a"; echo "built-in:"; echo "$b"; fail=1
fi
exit $fail
