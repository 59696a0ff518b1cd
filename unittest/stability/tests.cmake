# Run-away guard of the triaxial scene (examples/triaxial/in.guard) on a small
# scene of 27 grains, two platens and a ring of nodes (in.guard_test): the
# quiet scene runs through; each provoked run-away stops with the ERROR of
# fix halt naming the guard, before a lost atom or a NaN.  About 1 s in all.
set(_guard_dir ${CMAKE_CURRENT_LIST_DIR})
set(_guard_args -var pdir ${CMAKE_SOURCE_DIR}/potentials -var tri ${CMAKE_SOURCE_DIR}/examples/triaxial
  -in in.guard_test -log none -echo none)
membrane_add_lmp_test(stability_guard_ok
  COMMAND ${LMP} -var case ok ${_guard_args} WORKING_DIRECTORY ${_guard_dir}
  PASS_REGEX "GUARD_TEST done: case ok" FAIL_REGEX "ERROR|nan|Lost atoms" LABELS stability TIMEOUT 120)
foreach(_case overlap speed platen escape dt)
  membrane_add_lmp_test(stability_guard_${_case}
    COMMAND ${LMP} -var case ${_case} ${_guard_args} WORKING_DIRECTORY ${_guard_dir}
    PASS_REGEX "ERROR: Fix halt condition for fix-id guard_${_case} met on step"
    FAIL_REGEX "GUARD_TEST done|Lost atoms|[ (]nan[ )]" LABELS stability TIMEOUT 120)
endforeach()
# dt = 100 us: whichever guard fires first, it must be a guard (not lost atoms)
membrane_add_lmp_test(stability_guard_runaway
  COMMAND ${LMP} -var case runaway ${_guard_args} WORKING_DIRECTORY ${_guard_dir}
  PASS_REGEX "ERROR: Fix halt condition for fix-id guard_(overlap|platen|speed|escape) met on step"
  FAIL_REGEX "GUARD_TEST done|Lost atoms|[ (]nan[ )]" LABELS stability TIMEOUT 120)
# an inf velocity: guard_nan or LAMMPS's own non-numeric coordinates check
membrane_add_lmp_test(stability_guard_nan
  COMMAND ${LMP} -var case nan ${_guard_args} WORKING_DIRECTORY ${_guard_dir}
  PASS_REGEX "ERROR: Fix halt condition for fix-id guard_nan met on step|ERROR.*Non-numeric atom coords"
  FAIL_REGEX "GUARD_TEST done|Lost atoms" LABELS stability TIMEOUT 120)
# compute membrane/outside (grains beyond the node ring or a platen plane) on
# six grains of known position, 1 and 2 ranks; and its ERRORs
foreach(_np 1 2)
  membrane_add_lmp_test(stability_outside_np${_np}
    COMMAND ${MPIEXEC_BIN} -n ${_np} ${LMP} -var pdir ${CMAKE_SOURCE_DIR}/potentials -in in.outside_test -log none -echo none
    WORKING_DIRECTORY ${_guard_dir}
    PASS_REGEX "OUTSIDE_TEST count 3 rmax 0.0035" FAIL_REGEX "ERROR" LABELS stability TIMEOUT 120)
  # the same scene moved sideways: the axis is the lower platen's pivot
  membrane_add_lmp_test(stability_outside_offaxis_np${_np}
    COMMAND ${MPIEXEC_BIN} -n ${_np} ${LMP} -var pdir ${CMAKE_SOURCE_DIR}/potentials -var x0 2.5e-3 -var y0 -1.5e-3 -in in.outside_test -log none -echo none
    WORKING_DIRECTORY ${_guard_dir}
    PASS_REGEX "OUTSIDE_TEST count 3 rmax 0.0035" FAIL_REGEX "ERROR" LABELS stability TIMEOUT 120)
endforeach()
foreach(_case nofix notplaten nogroup emptygroup)
  set(_msg_nofix "platen fix ID nosuchfix does not exist")
  set(_msg_notplaten "fix nve is a fix nve, not a fix platen")
  set(_msg_nogroup "node group nosuchgroup does not exist")
  set(_msg_emptygroup "node group none has no atoms")
  membrane_add_lmp_test(stability_outside_error_${_case}
    COMMAND ${LMP} -var case ${_case} -var pdir ${CMAKE_SOURCE_DIR}/potentials -in in.outside_test -log none -echo none
    WORKING_DIRECTORY ${_guard_dir}
    PASS_REGEX "ERROR: Compute membrane/outside: ${_msg_${_case}}" LABELS stability TIMEOUT 120)
endforeach()
# compute membrane/guard (the guard's overlap, speed and non-finite checks)
# against compute pair/local and atom-style variables reduced by max, 1, 2
# and 4 ranks, newton on/off, two pair styles; its ERRORs
membrane_add_test(test_membrane_guard SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_membrane_guard.cpp
  NP 1 2 4 LABELS stability)
