# Install/uninstall the MEMBRANE package for LAMMPS's GNU make build
# (make yes-membrane / make no-membrane).  Styles that need the GRANULAR
# package are installed only when GRANULAR is installed, the OpenMP variant
# only when OPENMP is; the plugin files are never installed.

mode=$1

# enforce using portable C locale
LC_ALL=C
export LC_ALL

# arg1 = file, arg2 = file it depends on (in src/)
action () {
  if (test $mode = 0) then
    rm -f ../$1
  elif (! cmp -s $1 ../$1) then
    if (test -z "$2" || test -e ../$2) then
      cp $1 ..
      if (test $mode = 2) then
        echo "  updating src/$1"
      fi
    fi
  elif (test -n "$2") then
    if (test ! -e ../$2) then
      rm -f ../$1
    fi
  fi
}

# no dependency beyond MOLECULE (bonds)
action membrane_contact.h
action membrane_compile.h
action membrane_group_atoms.h
action bond_membrane.cpp
action bond_membrane.h
action fix_membrane_contacts.cpp
action fix_membrane_contacts.h
action fix_membrane_facets.cpp
action fix_membrane_facets.h
action fix_membrane_nve.cpp
action fix_membrane_nve.h
action fix_membrane_pressure.cpp
action fix_membrane_pressure.h
action fix_membrane_servo.cpp
action fix_membrane_servo.h
action compute_membrane_guard.cpp
action compute_membrane_guard.h

# need GRANULAR
action pair_gran_fazekas_history.cpp pair_gran_hooke_history.h
action pair_gran_fazekas_history.h pair_gran_hooke_history.h
action gran_sub_mod_fazekas.cpp granular_model.h
action gran_sub_mod_fazekas.h granular_model.h
action fix_platen_contact.cpp granular_model.h
action fix_platen_contact.h granular_model.h
action fix_platen.cpp granular_model.h
action fix_platen.h granular_model.h
action fix_platen_zcylinder.cpp granular_model.h
action fix_platen_zcylinder.h granular_model.h
action platen_seal.cpp granular_model.h
action platen_seal.h granular_model.h
action compute_membrane_outside.cpp granular_model.h
action compute_membrane_outside.h granular_model.h

# needs GRANULAR and OPENMP
if (test $mode = 0 || test -e ../pair_gran_hooke_history.h) then
  action pair_gran_fazekas_history_omp.cpp thr_omp.h
  action pair_gran_fazekas_history_omp.h thr_omp.h
fi
