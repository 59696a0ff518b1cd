# Foundation: the package is compiled in and listed, inputs run under MPI,
# the plugin loads into a LAMMPS without MEMBRANE, the force-style harness runs.
set(_fdir ${CMAKE_CURRENT_LIST_DIR})

# lmp -h names the MEMBRANE package and each of its styles
add_test(NAME foundation_help_lists_styles
  COMMAND ${_fdir}/check_help.sh ${LMP} ${CMAKE_SOURCE_DIR}/src/MEMBRANE)
set_tests_properties(foundation_help_lists_styles PROPERTIES ENVIRONMENT "${MEMBRANE_TEST_ENV}")

# an input using a MEMBRANE style runs on 2 MPI ranks, one domain each
membrane_add_lmp_test(foundation_mpirun_np2
  COMMAND ${MPIEXEC_BIN} -n 2 ${LMP} -in ${_fdir}/in.granular_box -var nx 2 -log none
  WORKING_DIRECTORY ${_fdir}
  PASS_REGEX "Loop time of [0-9.e+-]+ on 2 procs for 500 steps with 300 atoms"
  FAIL_REGEX "ERROR|WARNING: Lost atoms")

# the plugin into a LAMMPS that lacks MEMBRANE: styles appear, the input runs
if(TARGET membraneplugin AND MEMBRANE_BARE_LMP)
  membrane_add_lmp_test(foundation_plugin_load
    COMMAND ${_fdir}/check_plugin.sh ${MEMBRANE_BARE_LMP} $<TARGET_FILE:membraneplugin> ${_fdir}
    WORKING_DIRECTORY ${_fdir})
endif()

# the GNU make route: make yes-membrane with and without GRANULAR
add_test(NAME foundation_make_yes_membrane
  COMMAND ${_fdir}/check_make_install.sh ${LAMMPS_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src/MEMBRANE)
set_tests_properties(foundation_make_yes_membrane PROPERTIES ENVIRONMENT "${MEMBRANE_TEST_ENV}"
  PASS_REGULAR_EXPRESSION "ok: make yes-membrane" FAIL_REGULAR_EXPRESSION "FAIL:")
