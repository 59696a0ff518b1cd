# The pages and the README as a user meets them.
#
# docs_sphinx: the rst pages of doc/ build to HTML with Sphinx (Debian's
#   python3-sphinx, installed by tools/setup.sh) with warnings as errors, as
#   LAMMPS's own doc build does: doc/conf.py, doc/index.rst with a toctree of
#   every page; links to LAMMPS's own pages resolve to docs.lammps.org (conf.py).
#   -E reads every page again (an incremental build would not repeat the
#   warnings of unchanged pages); --keep-going lists all warnings, not the first.
#   Without sphinx-build the test is registered all the same and fails, saying
#   how to install it: the docs build is part of CI, not optional.
# docs_readme: every shell command in README.md's code blocks, run as written
#   from the repository root (unittest/docs/run_readme.py; it prints what it
#   skips and why: the setup commands and the demo), and the README's LAMMPS
#   input compared with examples/membrane/in.minimal.
find_program(SPHINX_BUILD sphinx-build)
if(SPHINX_BUILD)
  membrane_add_lmp_test(docs_sphinx
    COMMAND ${SPHINX_BUILD} -W --keep-going -E -q -b html
            -d ${CMAKE_BINARY_DIR}/doc-doctrees ${CMAKE_SOURCE_DIR}/doc ${CMAKE_BINARY_DIR}/doc-html
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} LABELS "docs" TIMEOUT 300)
else()
  message(STATUS "sphinx-build not found: test docs_sphinx will fail (apt-get install python3-sphinx; tools/setup.sh installs it)")
  membrane_add_lmp_test(docs_sphinx
    COMMAND bash -c "echo 'sphinx-build not found: apt-get install python3-sphinx (tools/setup.sh installs it)'; exit 1"
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} LABELS "docs" TIMEOUT 60)
endif()

# The README's commands name build/lmp: registered for the build in build/
# (tools/setup.sh's default, what CI runs), not for build-sanitize/ or others.
get_filename_component(_docs_bin "${CMAKE_BINARY_DIR}" REALPATH)
get_filename_component(_docs_readme_bin "${CMAKE_SOURCE_DIR}/build" REALPATH)
if(_docs_bin STREQUAL _docs_readme_bin)
  membrane_add_lmp_test(docs_readme
    COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/unittest/docs/run_readme.py --root ${CMAKE_SOURCE_DIR}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    PASS_REGEX "README commands OK" FAIL_REGEX "FAILED" LABELS "docs" TIMEOUT 900)
  set_tests_properties(docs_readme PROPERTIES PROCESSORS 2)
else()
  message(STATUS "docs_readme not registered: the README's commands use build/lmp, this build is ${CMAKE_BINARY_DIR}")
endif()
