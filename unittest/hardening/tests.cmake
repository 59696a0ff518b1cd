# Hardening (issue 7): bad input, restarts, rank invariance, valgrind.
set(_hdir ${CMAKE_CURRENT_LIST_DIR})
set(MEMBRANE_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with numpy for the tests and tools")

# bad input: every case of bad_input_cases.py ends in an ERROR that names the
# command and the problem, a non-zero exit, no crash and no hang; the cases
# tagged np2 also on 2 ranks (error->one vs error->all)
add_test(NAME hardening_bad_input
  COMMAND ${MEMBRANE_PYTHON} ${_hdir}/run_bad_input.py --lmp ${LMP} --source ${CMAKE_SOURCE_DIR})
add_test(NAME hardening_bad_input_np2
  COMMAND ${MEMBRANE_PYTHON} ${_hdir}/run_bad_input.py --lmp ${LMP} --source ${CMAKE_SOURCE_DIR}
          --np 2 --subset np2 --mpiexec ${MPIEXEC_BIN})
set_tests_properties(hardening_bad_input PROPERTIES ENVIRONMENT "${MEMBRANE_TEST_ENV}"
  TIMEOUT 600 LABELS "hardening;np1")
set_tests_properties(hardening_bad_input_np2 PROPERTIES ENVIRONMENT "${MEMBRANE_TEST_ENV}"
  TIMEOUT 600 LABELS "hardening;np2" PROCESSORS 2)

# whole scene (in.scene: demo-scale triaxial cell with every stateful fix):
# restart = continuous run bitwise (1 rank: write_restart between runs;
# 2 ranks: the restart command inside a run), write_data/read_data (what it
# carries, and the continuation without history-dependent forces), rank
# invariance 1/2/4 ranks, comm_style tiled + fix balance rcb and fix balance
# shift xyz (the triaxial scripts' recipe) within the
# round-off envelope of a 1-ulp-scale perturbation
set(_scene ${MEMBRANE_PYTHON} ${_hdir}/run_scene.py --lmp ${LMP} --source ${CMAKE_SOURCE_DIR}
  --mpiexec ${MPIEXEC_BIN})
add_test(NAME hardening_restart_np1 COMMAND ${_scene} restart --np 1 --how write_restart,restart_cmd)
add_test(NAME hardening_restart_np2 COMMAND ${_scene} restart --np 2 --how write_restart,restart_cmd --n1 1000 --n2 1000)
add_test(NAME hardening_data_np1 COMMAND ${_scene} data --np 1)
add_test(NAME hardening_ranks COMMAND ${_scene} ranks --nps 1,2,4 --tiled --n1 1000 --n2 1000)
set_tests_properties(hardening_restart_np1 hardening_data_np1 PROPERTIES
  ENVIRONMENT "${MEMBRANE_TEST_ENV}" TIMEOUT 900 LABELS "hardening;np1")
set_tests_properties(hardening_restart_np2 PROPERTIES
  ENVIRONMENT "${MEMBRANE_TEST_ENV}" TIMEOUT 900 LABELS "hardening;np2" PROCESSORS 2)
set_tests_properties(hardening_ranks PROPERTIES
  ENVIRONMENT "${MEMBRANE_TEST_ENV}" TIMEOUT 1200 LABELS "hardening;np4" PROCESSORS 4)

# valgrind (memcheck) on a short scene: 60 steps with write_restart and
# write_data, then 30 steps read back from the restart; any invalid access or
# use of uninitialised memory fails (Open MPI's own reports are suppressed
# with its shipped suppression file)
find_program(MEMBRANE_VALGRIND valgrind)
if(MEMBRANE_NATIVE)
  # valgrind 3.19 (Debian 12) cannot decode AVX-512 instructions ("vex
  # amd64->IR: unhandled instruction bytes: 0x62 ..."), which -march=native
  # emits on such CPUs: the memory check belongs to the default build
  message(STATUS "MEMBRANE: MEMBRANE_NATIVE=ON, hardening_valgrind is not registered "
    "(valgrind cannot run AVX-512 code; the default build has it)")
elseif(MEMBRANE_VALGRIND)
  add_test(NAME hardening_valgrind
    COMMAND ${MEMBRANE_PYTHON} ${_hdir}/run_valgrind.py --valgrind ${MEMBRANE_VALGRIND}
            --lmp ${LMP} --source ${CMAKE_SOURCE_DIR})
  set_tests_properties(hardening_valgrind PROPERTIES ENVIRONMENT "${MEMBRANE_TEST_ENV}"
    TIMEOUT 900 LABELS "hardening;valgrind;np1")
else()
  message(WARNING "MEMBRANE: valgrind not found, hardening_valgrind is not registered "
    "(apt-get install valgrind)")
endif()

# energy (issue 7, items 5 and 6), with tools/energy_balance.py on the file of
# examples/triaxial/in.energy: the closed scene (no dashpots, no friction,
# platens at rest) conserves kinetic + elastic + pV energy to second order in
# dt; the whole scene's balance (stored + dissipated = work of pressure,
# drives and seals) closes within 1 % at 0.5 and 0.25 us and improves with dt
add_test(NAME hardening_energy_conservation COMMAND ${_scene} conservation --np 1 --n1 1000 --n2 0)
add_test(NAME hardening_energy_balance COMMAND ${_scene} balance --np 1 --n1 1000 --n2 0)
set_tests_properties(hardening_energy_conservation hardening_energy_balance PROPERTIES
  ENVIRONMENT "${MEMBRANE_TEST_ENV}" TIMEOUT 600 LABELS "hardening;energy;np1")
