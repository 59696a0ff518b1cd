# fix platen (src/MEMBRANE/fix_platen.*) and the hard cylinder of the preparation
membrane_add_test(test_platen SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_platen.cpp NP 1 2
  LABELS platen)
# LAMMPS's fix regression harness (positions, velocities, global vector after
# a run, a restart and with rRESPA), unittest/force-styles/membrane-in.platen
membrane_add_yaml_test(membrane-fix-platen.yaml test_fix_timestep CASES plain)
