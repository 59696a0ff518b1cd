# MEMBRANE: a LAMMPS package for DEM triaxial shear tests inside a flexible
# membrane.  This top-level project
#   * builds the pinned LAMMPS (or -D LAMMPS_SOURCE_DIR=<your tree>) with MEMBRANE
#     compiled in, in a cache outside the build tree (tools/lammps-build.sh),
#     and links build/lmp and build/liblammps.so to it;
#   * builds membraneplugin.so for LAMMPS binaries that cannot be rebuilt;
#   * builds and registers the tests (unittest/) with CTest.
cmake_minimum_required(VERSION 3.19)
project(MEMBRANE LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MEMBRANE_WITH_KSPACE "Also build LAMMPS's KSPACE package with FFTW3 (charged grains)" OFF)
option(MEMBRANE_ENABLE_TESTING "Build the tests" ON)
option(MEMBRANE_NATIVE "Build LAMMPS, the plugin and the tests for this machine's CPU (-march=native)" OFF)
set(MEMBRANE_SANITIZE "" CACHE STRING "Sanitizers for the tests and plugin, e.g. address,undefined")

set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS source tree (default: the pinned 4Feb2025 from Debian)")
if(NOT LAMMPS_SOURCE_DIR)
  execute_process(COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/fetch-lammps.sh
    OUTPUT_VARIABLE _src OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "MEMBRANE: could not fetch the pinned LAMMPS source (tools/fetch-lammps.sh)")
  endif()
  set(LAMMPS_SOURCE_DIR ${_src} CACHE PATH "LAMMPS source tree" FORCE)
endif()
if(NOT EXISTS ${LAMMPS_SOURCE_DIR}/src/version.h)
  message(FATAL_ERROR "MEMBRANE: LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR} holds no LAMMPS source (src/version.h)")
endif()
message(STATUS "MEMBRANE: LAMMPS source ${LAMMPS_SOURCE_DIR}")

find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(OpenMP REQUIRED COMPONENTS CXX)

# LAMMPS with MEMBRANE inside, built (or reused) in the cache at every build
if(MEMBRANE_WITH_KSPACE)
  set(_kspace ON)
else()
  set(_kspace OFF)
endif()
set(_native "")
if(MEMBRANE_NATIVE)
  set(_native --native)
  add_compile_options(-march=native)
endif()
set(MEMBRANE_LAMMPS_BUILD "" CACHE PATH
  "Use this existing LAMMPS build (e.g. from tools/dev-build.sh) instead of the cached one")
if(MEMBRANE_LAMMPS_BUILD)
  add_custom_target(lammps_cached ALL
    COMMAND ${CMAKE_COMMAND} -E create_symlink ${MEMBRANE_LAMMPS_BUILD}/lmp ${CMAKE_BINARY_DIR}/lmp
    COMMAND ${CMAKE_COMMAND} -E create_symlink ${MEMBRANE_LAMMPS_BUILD}/liblammps.so ${CMAKE_BINARY_DIR}/liblammps.so
    COMMAND ${CMAKE_COMMAND} -E create_symlink ${MEMBRANE_LAMMPS_BUILD}/liblammps.so.0 ${CMAKE_BINARY_DIR}/liblammps.so.0
    COMMAND ${CMAKE_COMMAND} -E create_symlink ${MEMBRANE_LAMMPS_BUILD} ${CMAKE_BINARY_DIR}/lammps-build
    BYPRODUCTS ${CMAKE_BINARY_DIR}/liblammps.so ${CMAKE_BINARY_DIR}/lmp)
else()
  add_custom_target(lammps_cached ALL
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/lammps-build.sh --source ${LAMMPS_SOURCE_DIR}
            --link ${CMAKE_BINARY_DIR} --kspace ${_kspace} ${_native}
    BYPRODUCTS ${CMAKE_BINARY_DIR}/liblammps.so ${CMAKE_BINARY_DIR}/lmp
    COMMENT "LAMMPS + MEMBRANE (cached build, see tools/lammps-build.sh)"
    USES_TERMINAL)
  if(MEMBRANE_ENABLE_TESTING)
    # the same LAMMPS without MEMBRANE, to test the plugin as a user would load it
    add_custom_target(lammps_bare ALL
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/lammps-build.sh --source ${LAMMPS_SOURCE_DIR}
              --link ${CMAKE_BINARY_DIR}/bare --kspace ${_kspace} --bare ${_native}
      COMMENT "LAMMPS without MEMBRANE for the plugin test (cached build)"
      USES_TERMINAL)
    add_dependencies(lammps_bare lammps_cached)   # one LAMMPS build at a time
    set(MEMBRANE_BARE_LMP ${CMAKE_BINARY_DIR}/bare/lmp)
  endif()
endif()

add_library(lammps SHARED IMPORTED GLOBAL)
set_target_properties(lammps PROPERTIES IMPORTED_LOCATION ${CMAKE_BINARY_DIR}/liblammps.so
  IMPORTED_NO_SONAME FALSE)
target_include_directories(lammps INTERFACE ${LAMMPS_SOURCE_DIR}/src ${LAMMPS_SOURCE_DIR}/src/GRANULAR
  ${LAMMPS_SOURCE_DIR}/src/MOLECULE ${LAMMPS_SOURCE_DIR}/src/OPENMP ${CMAKE_CURRENT_SOURCE_DIR}/src/MEMBRANE)
target_compile_definitions(lammps INTERFACE LAMMPS_SMALLBIG LAMMPS_GZIP LAMMPS_PNG LAMMPS_JPEG)
target_link_libraries(lammps INTERFACE MPI::MPI_CXX)
add_dependencies(lammps lammps_cached)

# the plugin: the same package sources, registered through lammpsplugin_init
file(GLOB MEMBRANE_PLUGIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/MEMBRANE/membraneplugin.cpp)
option(MEMBRANE_BUILD_PLUGIN "Build membraneplugin.so" ON)
if(MEMBRANE_PLUGIN_SOURCES AND MEMBRANE_BUILD_PLUGIN)
  include(${CMAKE_CURRENT_SOURCE_DIR}/src/MEMBRANE/plugin_sources.cmake)
  add_library(membraneplugin MODULE ${MEMBRANE_PLUGIN_SOURCES} ${MEMBRANE_PLUGIN_STYLE_SOURCES})
  target_include_directories(membraneplugin PRIVATE ${LAMMPS_SOURCE_DIR}/src ${LAMMPS_SOURCE_DIR}/src/GRANULAR
    ${LAMMPS_SOURCE_DIR}/src/MOLECULE ${LAMMPS_SOURCE_DIR}/src/OPENMP ${CMAKE_CURRENT_SOURCE_DIR}/src/MEMBRANE)
  target_compile_definitions(membraneplugin PRIVATE LAMMPS_SMALLBIG LMP_PLUGIN_MEMBRANE)
  target_link_libraries(membraneplugin PRIVATE MPI::MPI_CXX)
  # the plugin's copy of each class stays its own (no interposition by a LAMMPS
  # binary that has the package compiled in); only lammpsplugin_init is exported
  set_target_properties(membraneplugin PROPERTIES PREFIX "" SUFFIX ".so"
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  add_dependencies(membraneplugin lammps_cached)
endif()

if(MEMBRANE_ENABLE_TESTING)
  enable_testing()
  add_subdirectory(unittest)
endif()
