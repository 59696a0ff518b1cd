# The README's demo: preparation + run (c) to 10 % strain at the demo scale,
# as `tools/setup.sh demo` runs it (about 4 minutes on 2 cores); passes when
# run (c) reaches 10 % with no grain outside the membrane, no error, no NaN,
# and every fix's restart data read back at every stage (in.prepare's
# 'clear' + read_restart, in.run's read_restart): run.sh greps the logs for
# "Unused restart file" and fails with an ERROR line (checked: without the
# 'unfix cyl' of in.prepare's stage 3 it fails on the cylinder's history).
# It runs in a fresh folder of the build tree (OUT), so that neither an
# earlier demo in examples/triaxial/out-demo (whose finished run would print
# no PROGRESS line) nor an earlier test changes what is tested.
membrane_add_lmp_test(triaxial_demo
  COMMAND bash -c "rm -rf ${CMAKE_BINARY_DIR}/triaxial-demo && OUT=${CMAKE_BINARY_DIR}/triaxial-demo bash ${CMAKE_SOURCE_DIR}/examples/triaxial/run.sh demo ${LMP}"
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/examples/triaxial
  PASS_REGEX "PROGRESS run c: strain 0.1000 of 0.10, sigma/sigma0 [0-9.]+, eps_v [-0-9.e]+, outside \\(last window\\) 0,"
  FAIL_REGEX "ERROR|nan|Lost atoms|Unused restart file" LABELS "triaxial;demo" TIMEOUT 1500)
set_tests_properties(triaxial_demo PROPERTIES PROCESSORS 2)

# The shear-band fitter of tools/triaxial_morphology.py on synthetic grain
# sets (a plane band, a pair of coaxial cones, no band): model, inclination,
# thickness, axisymmetry index (about 10 s).
membrane_add_lmp_test(triaxial_morphology
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/unittest/triaxial/test_morphology.py
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/unittest/triaxial
  PASS_REGEX "Ran 3 tests.*OK" FAIL_REGEX "FAIL|Error" LABELS "triaxial" TIMEOUT 300)

# tools/triaxial_analysis.py on a synthetic output folder (a curve with
# repeated headers and a restart, a dump with a plane band; an old-format
# curve without the sigma/(F0/A) column): start ratio, window means, last
# 1 %, Mohr-Coulomb angles, linear and log sections (about 3 s).
membrane_add_lmp_test(triaxial_analysis
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/unittest/triaxial/test_analysis.py
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/unittest/triaxial
  PASS_REGEX "Ran 6 tests.*OK" FAIL_REGEX "FAIL|Error" LABELS "triaxial" TIMEOUT 300)

# tools/triaxial_ensemble.py on three synthetic seed folders (curves of a
# known shape with block-centred noise, repeated headers, a restart that
# writes steps again, old and new column layouts), plus a folder with runs
# missing, an incomplete run with a half-written last line and the same
# folder given three times: tilt effect b - a, re-rise, ensemble mean and
# sd, peak, window noise, the rate effect in the first 1 % (about 2 s).
membrane_add_lmp_test(triaxial_ensemble
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/unittest/triaxial/test_ensemble.py
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/unittest/triaxial
  PASS_REGEX "Ran 8 tests.*OK" FAIL_REGEX "FAIL|Error" LABELS "triaxial" TIMEOUT 300)

# tools/triaxial_packing.py (the prepared sample's volume fraction, whole,
# in the core away from the walls, radial profile) on a simple cubic
# lattice: pi/6 within the sampling error (about 1 s)
membrane_add_lmp_test(triaxial_packing
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/unittest/triaxial/test_packing.py
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/unittest/triaxial
  PASS_REGEX "Ran 1 test.*OK" FAIL_REGEX "FAIL|Error" LABELS "triaxial" TIMEOUT 300)
