# MEMBRANE: the membrane (issue 4): bond style membrane, fix membrane/pressure,
# tools/membrane_lattice.py
set(_mdir ${CMAKE_CURRENT_LIST_DIR})
membrane_add_test(test_membrane_physics SOURCES ${_mdir}/test_membrane_physics.cpp NP 1
  LABELS membrane)
membrane_add_test(test_membrane_parallel SOURCES ${_mdir}/test_membrane_parallel.cpp NP 1 2 4
  LABELS membrane)
membrane_add_test(test_membrane_errors SOURCES ${_mdir}/test_membrane_errors.cpp NP 1
  LABELS membrane)
# fix membrane/servo (the undrained test's controller)
membrane_add_test(test_membrane_servo SOURCES ${_mdir}/test_membrane_servo.cpp NP 1 2
  LABELS membrane)
# fix membrane/nve (the nodes' integrator from a list of them) against fix nve
membrane_add_test(test_membrane_nve SOURCES ${_mdir}/test_membrane_nve.cpp NP 1 2 4
  LABELS membrane)
foreach(_t test_membrane_physics test_membrane_parallel test_membrane_errors test_membrane_servo
    test_membrane_nve)
  target_include_directories(${_t} PRIVATE ${_mdir})
endforeach()
# the harness's omp (no membrane/omp style), kokkos_omp (no KOKKOS) and
# numdiff (no EXTRA-FIX; and the dashpot is not conservative) cases would SKIP
membrane_add_yaml_test(membrane-bond-membrane.yaml test_bond_style CASES plain single extract)
# fix membrane/pressure in LAMMPS's fix harness (fourmol force field + a small
# membrane read with read_data ... add append); omp/kokkos_omp would SKIP
membrane_add_yaml_test(membrane-fix_timestep-membrane_pressure.yaml test_fix_timestep CASES plain)
# the example runs, and its first line has the analytic axial pull of the
# sealed end rings, sqrt(3)*ks*N*s = 0.016454483 N (N = 38, s = 0.5e-3)
membrane_add_lmp_test(membrane_example COMMAND ${LMP} -in in.membrane -log none
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/examples/membrane
  PASS_REGEX " 0 +0 +0.0001012117 +0 +0.0060621778 +0 +0.00011417119 +1.7081901e-07 +0.016454483 +-0.016454483"
  FAIL_REGEX "ERROR" LABELS membrane)
