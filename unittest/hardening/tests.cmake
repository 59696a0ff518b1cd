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
