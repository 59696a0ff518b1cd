# Included by LAMMPS's own cmake/CMakeLists.txt right after `project(lammps)`
# through -D CMAKE_PROJECT_lammps_INCLUDE=<this file>.  It compiles the
# MEMBRANE package into the LAMMPS library without editing any LAMMPS file:
#
#  1. it registers MEMBRANE's style headers in the same global lists that
#     LAMMPS's RegisterStyles() fills, *before* LAMMPS generates its
#     style_*.h headers, so `pair_style`, `bond_style`, `fix` and the
#     granular sub-model factory (GRAN_SUB_MOD_CLASS) see our styles;
#  2. at the end of LAMMPS's configure step (cmake_language(DEFER)), once the
#     `lammps` target exists, it adds our sources and include directory and
#     rewrites lmpinstalledpkgs.h so `lmp -h` lists MEMBRANE as a package.
#
# MEMBRANE_PACKAGE_DIR must point at the package sources (src/MEMBRANE).
cmake_minimum_required(VERSION 3.19) # cmake_language(DEFER)

if(NOT MEMBRANE_PACKAGE_DIR)
  message(FATAL_ERROR "MEMBRANE: set -D MEMBRANE_PACKAGE_DIR=<path to src/MEMBRANE>")
endif()
get_filename_component(MEMBRANE_PACKAGE_DIR "${MEMBRANE_PACKAGE_DIR}" ABSOLUTE)
# MEMBRANE_BARE: the same build without the package (an empty package dir
# keeps every compile line equal, so ccache shares all objects)
if(NOT MEMBRANE_BARE AND NOT EXISTS "${MEMBRANE_PACKAGE_DIR}/membrane_contact.h")
  message(FATAL_ERROR "MEMBRANE: ${MEMBRANE_PACKAGE_DIR} does not hold the MEMBRANE package")
endif()

# LAMMPS puts its own modules on CMAKE_MODULE_PATH only later; load the style
# helper from its known place relative to LAMMPS's cmake/ directory.
include(${CMAKE_CURRENT_SOURCE_DIR}/Modules/StyleHeaderUtils.cmake)
RegisterStyles(${MEMBRANE_PACKAGE_DIR})

function(membrane_attach_to_lammps)
  if(NOT TARGET lammps)
    message(FATAL_ERROR "MEMBRANE: the LAMMPS build defined no 'lammps' target")
  endif()
  if(NOT PKG_GRANULAR)
    message(FATAL_ERROR "MEMBRANE requires the GRANULAR package: add -D PKG_GRANULAR=ON")
  endif()
  if(NOT PKG_MOLECULE)
    message(FATAL_ERROR "MEMBRANE requires the MOLECULE package (bonds): add -D PKG_MOLECULE=ON")
  endif()
  file(GLOB _membrane_sources CONFIGURE_DEPENDS ${MEMBRANE_PACKAGE_DIR}/[^.]*.cpp)
  # the OpenMP variants are only compiled when the OPENMP package is on
  if(NOT PKG_OPENMP)
    list(FILTER _membrane_sources EXCLUDE REGEX "_omp\\.cpp$")
  endif()
  # plugin registration is built separately as membraneplugin.so
  list(FILTER _membrane_sources EXCLUDE REGEX "membraneplugin\\.cpp$")
  target_include_directories(lammps PRIVATE ${MEMBRANE_PACKAGE_DIR})
  if(MEMBRANE_BARE)
    message(STATUS "MEMBRANE: bare build, the package is not compiled in")
    return()
  endif()
  target_sources(lammps PRIVATE ${_membrane_sources})

  # installed packages list, as LAMMPS writes it, plus MEMBRANE
  set(_pkgs MEMBRANE)
  foreach(_pkg ${STANDARD_PACKAGES} ${SUFFIX_PACKAGES})
    if(PKG_${_pkg})
      list(APPEND _pkgs ${_pkg})
    endif()
  endforeach()
  list(SORT _pkgs)
  set(_txt "#ifndef LMP_INSTALLED_PKGS_H\n#define LMP_INSTALLED_PKGS_H\n")
  string(APPEND _txt "const char * LAMMPS_NS::LAMMPS::installed_packages[] =  {\n")
  foreach(_pkg ${_pkgs})
    string(APPEND _txt "  \"${_pkg}\",\n")
  endforeach()
  string(APPEND _txt "  NULL\n};\n#endif\n\n")
  file(WRITE "${LAMMPS_STYLE_HEADERS_DIR}/lmpinstalledpkgs.h.tmp" "${_txt}")
  execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different
    "${LAMMPS_STYLE_HEADERS_DIR}/lmpinstalledpkgs.h.tmp" "${LAMMPS_STYLE_HEADERS_DIR}/lmpinstalledpkgs.h")
  list(LENGTH _membrane_sources _n)
  message(STATUS "MEMBRANE: compiled into LAMMPS (${_n} source files from ${MEMBRANE_PACKAGE_DIR})")
endfunction()
cmake_language(DEFER CALL membrane_attach_to_lammps)
