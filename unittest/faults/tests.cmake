# Faults survived (issue 22, doc/hardening.rst "Faults survived"): the
# triaxial inputs at the demo scale killed with SIGKILL at three random
# moments and resumed, killed while a restart is written, stopped by an
# unwritable or full disk, and run for 21,700 steps with fix balance on 1, 2
# and 4 ranks.  unittest/faults/check_faults.py says what each case checks;
# faults_prepare makes the prepared sample that the others copy (a CTest
# fixture: they run after it, and not at all when it fails).  The seed of the
# kill moments is drawn anew at every run and printed (--seed repeats it).
set(_fdir ${CMAKE_CURRENT_LIST_DIR})
set(_faults /usr/bin/python3 ${_fdir}/check_faults.py --lmp ${LMP} --work ${CMAKE_BINARY_DIR}/faults)
membrane_add_lmp_test(faults_prepare
  COMMAND ${_faults} prepare WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  PASS_REGEX "FAULTS prepare: pass" FAIL_REGEX "FAIL|Traceback" LABELS "faults" TIMEOUT 600)
set_tests_properties(faults_prepare PROPERTIES FIXTURES_SETUP faults_prep)
foreach(_case kill write disk balance)
  membrane_add_lmp_test(faults_${_case}
    COMMAND ${_faults} ${_case} WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
    PASS_REGEX "FAULTS ${_case}: pass" FAIL_REGEX "FAIL|Traceback" LABELS "faults" TIMEOUT 900)
  set_tests_properties(faults_${_case} PROPERTIES FIXTURES_REQUIRED faults_prep)
endforeach()
# write and disk share the uninterrupted run to 1 % (ref-1pct): one after the other
set_tests_properties(faults_write faults_disk PROPERTIES RESOURCE_LOCK faults_ref1pct)
set_tests_properties(faults_balance PROPERTIES PROCESSORS 2)
