# fix platen and fix platen/zcylinder (src/MEMBRANE/fix_platen*.*, platen_seal.*)
membrane_add_test(test_platen SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_platen.cpp NP 1 2
  LABELS platen)
# LAMMPS's fix regression harness (positions, velocities, global vector after
# a run, a restart and with rRESPA), unittest/force-styles/membrane-in.platen
membrane_add_yaml_test(membrane-fix-platen.yaml test_fix_timestep CASES plain)

# the example runs as shipped: three stages with mode switches, no error, no NaN, no lost atoms
membrane_add_lmp_test(platen_example
  COMMAND ${LMP} -in in.platen -log none -echo none
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/examples/platen
  PASS_REGEX "Loop time of [0-9.e+-]+ on 1 procs for 30000 steps with 400 atoms"
  FAIL_REGEX "ERROR|nan|Lost atoms" LABELS platen TIMEOUT 600)
# energy bookkeeping of fix platen (vector 20-24): balances against the
# spheres' kinetic energy and known forces, restart and rank count
membrane_add_test(test_platen_energy SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_platen_energy.cpp
  NP 1 2 LABELS platen)
