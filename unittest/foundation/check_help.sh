#!/usr/bin/env bash
# usage: check_help.sh LMP PACKAGE_DIR
# Passes when `LMP -h` lists MEMBRANE among the installed packages and every
# pair, bond, fix, compute and command style declared in PACKAGE_DIR/*.h
# (granular sub-models and internal upper-case styles are not listed by -h;
# the contact tests use them).
set -u
lmp=$1 pkg=$2
help=$("$lmp" -h) || { echo "FAIL: $lmp -h exited non-zero"; exit 1; }
fail=0
# the package list sits between "Installed packages:" and the next "*" header
pkgs=$(printf '%s\n' "$help" | sed -n '/^Installed packages:/,/^\* /p')
if printf '%s\n' "$pkgs" | grep -qw MEMBRANE; then echo "ok: package MEMBRANE installed"
else echo "FAIL: MEMBRANE not among installed packages"; fail=1; fi
n=0
for kind in Pair Bond Fix Compute Command; do
  # from the kind's header to the next "* ..." header
  section=$(printf '%s\n' "$help" | awk -v h="* ${kind} styles" 'index($0, h) == 1 {on = 1; next} /^\* / {on = 0} on')
  for name in $(sed -n "s/^${kind}Style(\([^,]*\),.*/\1/p" "$pkg"/*.h); do
    # internal styles (upper case, e.g. fix MEMBRANE_CONTACTS) are not listed
    case $name in *[a-z]*) ;; *) echo "ok: $kind style $name internal, not listed"; continue ;; esac
    n=$((n + 1))
    if printf '%s\n' "$section" | tr -s ' ' '\n' | grep -qxF "$name"; then echo "ok: $kind style $name"
    else echo "FAIL: $kind style $name not listed by $lmp -h"; fail=1; fi
  done
done
[ "$n" -gt 0 ] || { echo "FAIL: no styles found in $pkg"; fail=1; }
exit $fail
