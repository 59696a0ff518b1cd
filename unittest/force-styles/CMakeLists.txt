# LAMMPS's force-style regression harness, compiled from the pinned LAMMPS
# source (unittest/force-styles) against our LAMMPS build and Debian's
# googletest/libyaml, offline.  YAML files and their inputs live here;
# membrane_add_yaml_test(<yaml> <tester>) registers one.
set(LMP_FS ${LAMMPS_SOURCE_DIR}/unittest/force-styles)
add_library(style_tests STATIC ${LMP_FS}/yaml_writer.cpp ${LMP_FS}/error_stats.cpp
  ${LMP_FS}/test_config_reader.cpp ${LMP_FS}/test_main.cpp)
target_compile_definitions(style_tests PRIVATE TEST_INPUT_FOLDER=${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(style_tests PUBLIC ${LMP_FS} ${LAMMPS_SOURCE_DIR}/unittest)
target_link_libraries(style_tests PUBLIC GTest::gmock GTest::gtest PkgConfig::YAML lammps)

foreach(tester test_pair_style test_bond_style test_fix_timestep)
  add_executable(${tester} ${LMP_FS}/${tester}.cpp)
  target_link_libraries(${tester} PRIVATE style_tests lammps)
endforeach()

# membrane_add_yaml_test(<yaml> <tester> CASES <case> ...): runs the named
# gtest cases of the tester (e.g. plain omp single extract) on the YAML; the
# cases for packages we do not build (kokkos_omp, gpu, intel, opt) are left
# out by name, so any SKIPPED among the named ones fails the test.
function(membrane_add_yaml_test yaml tester)
  cmake_parse_arguments(Y "" "" "CASES" ${ARGN})
  if(NOT Y_CASES)
    message(FATAL_ERROR "membrane_add_yaml_test(${yaml}): name the CASES to run")
  endif()
  if(tester STREQUAL "test_pair_style")
    set(_suite PairStyle)
  elseif(tester STREQUAL "test_bond_style")
    set(_suite BondStyle)
  else()
    set(_suite FixTimestep)
  endif()
  set(_filter "")
  foreach(c ${Y_CASES})
    list(APPEND _filter "${_suite}.${c}")
  endforeach()
  string(REPLACE ";" ":" _filter "${_filter}")
  get_filename_component(_n ${yaml} NAME_WE)
  set(tname YAML:${_n})
  add_test(NAME ${tname} COMMAND ${tester} ${MEMBRANE_FS_SOURCE_DIR}/${yaml} --gtest_filter=${_filter}
    WORKING_DIRECTORY ${MEMBRANE_FS_BINARY_DIR})
  # MEMBRANE_TEST_ENV has MALLOC_PERTURB_ (unittest/CMakeLists.txt): here it
  # found LAMMPS 4Feb2025's pair granular leaving its global cutoff unset
  # after read_restart (granular-pair-granular_fazekas.yaml)
  set_tests_properties(${tname} PROPERTIES ENVIRONMENT "${MEMBRANE_TEST_ENV}"
    FAIL_REGULAR_EXPRESSION "${MEMBRANE_SKIP_IS_FAILURE}" LABELS "yaml" TIMEOUT 300)
endfunction()
set(MEMBRANE_FS_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "")
set(MEMBRANE_FS_BINARY_DIR ${CMAKE_CURRENT_BINARY_DIR} CACHE INTERNAL "")

# a built-in granular style, to show the harness runs granular YAMLs here
# (single() is tested with atom_style full by the harness: not for granular)
membrane_add_yaml_test(granular-pair-gran_hertz_history.yaml test_pair_style CASES plain omp extract)
