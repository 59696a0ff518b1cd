# contact law (issue 3)
set(_cdir ${CMAKE_CURRENT_LIST_DIR})
membrane_add_test(test_contact_law SOURCES ${_cdir}/test_contact_law.cpp LABELS contact)
membrane_add_test(test_contact_physics SOURCES ${_cdir}/test_contact_physics.cpp LABELS contact)
# RestartEqualsContinuousRun/granular hung about once in 100 runs on 2 ranks
# until 2026-12-16: LAMMPS 4Feb2025's pair granular left its global cutoff
# unset after read_restart, and two ranks with different garbage disagreed on
# the neighbor bins (tools/patches/lammps-pair-granular-cutoff.patch;
# PairGranularRestart.CutoffIsTheOneBeforeTheRestart).  A normal run takes
# 1-2 s (40 s on a loaded machine): the timeout of 180 s ends a hang early.
membrane_add_test(test_contact_invariance SOURCES ${_cdir}/test_contact_invariance.cpp
  NP 1 2 4 LABELS contact TIMEOUT 180)
membrane_add_test(test_contact_energy SOURCES ${_cdir}/test_contact_energy.cpp
  NP 1 2 4 LABELS contact)
membrane_add_test(test_contact_errors SOURCES ${_cdir}/test_contact_errors.cpp LABELS contact)
membrane_add_yaml_test(granular-pair-gran_fazekas_history.yaml test_pair_style CASES plain omp extract)
membrane_add_yaml_test(granular-pair-gran_fazekas_history_literal.yaml test_pair_style CASES plain omp extract)
# the stable dashpot with the inertia shared by 3 contacts (tshare 3)
membrane_add_yaml_test(granular-pair-gran_fazekas_history_tshare.yaml test_pair_style CASES plain omp extract)
# tdamp body: the dashpot of each body's own contacts (fix MEMBRANE_CONTACTS)
membrane_add_yaml_test(granular-pair-gran_fazekas_history_body.yaml test_pair_style CASES plain omp extract)
# pair granular has no /omp variant
membrane_add_yaml_test(granular-pair-granular_fazekas.yaml test_pair_style CASES plain extract)
# the example runs as shipped (serial and 2 ranks) and gives the model sheet's
# ~61-step Hertz collision at 0.8 m/s
foreach(np 1 2)
  membrane_add_lmp_test(contact_example_collision_np${np}
    COMMAND ${MPIEXEC_BIN} -n ${np} ${LMP} -in in.collision -log none -echo none
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/examples/contact
    PASS_REGEX "head-on at 0.8 m/s: contact 61 steps of 1e-6 s, restitution 0.94"
    FAIL_REGEX "ERROR|nan" LABELS contact)
endforeach()
