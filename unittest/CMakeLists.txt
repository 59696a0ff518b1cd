# MEMBRANE tests.  Three kinds:
#  * physics/unit tests in C++ (gtest, LAMMPS as a library), each run on the
#    rank counts it names (membrane_add_test ... NP 1 2 4);
#  * LAMMPS's own force-style regression harness from the pinned source
#    (test_pair_style, test_bond_style, test_fix_timestep), fed with our YAML
#    files in unittest/force-styles/ (membrane_add_yaml_tests);
#  * input-level tests that run build/lmp (or mpirun build/lmp) on an input
#    and check its output (membrane_add_lmp_test).
# A gtest that SKIPs a case fails here: a skipped check is not a pass.
find_package(GTest REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
find_program(MPIEXEC_BIN NAMES mpiexec mpirun REQUIRED)

set(MEMBRANE_TEST_ENV
  "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  "OMPI_MCA_rmaps_base_oversubscribe=1" "OMPI_MCA_btl_vader_single_copy_mechanism=none"
  "OMPI_MCA_mpi_yield_when_idle=1" "OMPI_MCA_hwloc_base_binding_policy=none"
  "OMP_NUM_THREADS=1" "OMP_PROC_BIND=false" "OMP_WAIT_POLICY=passive"
  "MEMBRANE_BUILD_DIR=${CMAKE_BINARY_DIR}" "MEMBRANE_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
  # glibc fills every allocation with a fixed pattern: a read of memory that
  # was never set (LAMMPS 4Feb2025's pair granular cutoff after read_restart,
  # tools/patches) fails every time instead of now and then
  "MALLOC_PERTURB_=165")
set(MEMBRANE_SKIP_IS_FAILURE "\\[  SKIPPED \\]")

add_library(membrane_test_main STATIC membrane_test_main.cpp)
target_link_libraries(membrane_test_main PUBLIC GTest::gtest MPI::MPI_CXX)

# membrane_add_test(<name> SOURCES a.cpp ... [NP 1 2 4] [LABELS ...] [TIMEOUT s])
function(membrane_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;NP;LABELS" ${ARGN})
  if(NOT T_NP)
    set(T_NP 1)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE membrane_test_main lammps GTest::gmock)
  target_compile_definitions(${name} PRIVATE MEMBRANE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    MEMBRANE_BUILD_DIR="${CMAKE_BINARY_DIR}")
  foreach(np ${T_NP})
    if(np EQUAL 1)
      set(tname ${name})
      add_test(NAME ${tname} COMMAND ${name})
    else()
      set(tname ${name}_np${np})
      add_test(NAME ${tname} COMMAND ${MPIEXEC_BIN} -n ${np} $<TARGET_FILE:${name}>)
    endif()
    set_tests_properties(${tname} PROPERTIES ENVIRONMENT "${MEMBRANE_TEST_ENV}"
      FAIL_REGULAR_EXPRESSION "${MEMBRANE_SKIP_IS_FAILURE}" TIMEOUT ${T_TIMEOUT}
      LABELS "${T_LABELS};np${np}" PROCESSORS ${np})
  endforeach()
endfunction()

# membrane_add_lmp_test(<name> COMMAND <args...> [PASS_REGEX r] [FAIL_REGEX r] [WILL_FAIL])
# runs in unittest/inputs with build/lmp on PATH-independent absolute paths
function(membrane_add_lmp_test name)
  cmake_parse_arguments(T "WILL_FAIL" "PASS_REGEX;FAIL_REGEX;TIMEOUT;WORKING_DIRECTORY" "COMMAND;LABELS" ${ARGN})
  if(NOT T_WORKING_DIRECTORY)
    set(T_WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/inputs)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  add_test(NAME ${name} COMMAND ${T_COMMAND} WORKING_DIRECTORY ${T_WORKING_DIRECTORY})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${MEMBRANE_TEST_ENV}" TIMEOUT ${T_TIMEOUT}
    LABELS "${T_LABELS}")
  if(T_PASS_REGEX)
    set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "${T_PASS_REGEX}")
  endif()
  if(T_FAIL_REGEX)
    set_tests_properties(${name} PROPERTIES FAIL_REGULAR_EXPRESSION "${T_FAIL_REGEX}")
  endif()
  if(T_WILL_FAIL)
    set_tests_properties(${name} PROPERTIES WILL_FAIL TRUE)
  endif()
endfunction()

set(LMP ${CMAKE_BINARY_DIR}/lmp)

add_subdirectory(force-styles)
# each area (foundation, contact, membrane, platen, ...) registers its tests in
# unittest/<area>/tests.cmake; -D MEMBRANE_TEST_AREAS="a;b" restricts to some
set(MEMBRANE_TEST_AREAS "" CACHE STRING "Test areas to build (default: all)")
file(GLOB _test_cmake CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/tests.cmake)
foreach(f ${_test_cmake})
  get_filename_component(_dir ${f} DIRECTORY)
  get_filename_component(_area ${_dir} NAME)
  if(MEMBRANE_TEST_AREAS AND NOT _area IN_LIST MEMBRANE_TEST_AREAS)
    continue()
  endif()
  include(${f})
endforeach()
