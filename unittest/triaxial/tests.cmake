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

# The tools' unit tests (stdlib unittest, a few seconds each), name and
# number of tests:
#   morphology  the shear-band fitter of tools/triaxial_morphology.py on
#               synthetic grain sets (a plane band, a pair of coaxial cones,
#               no band): model, inclination, thickness, axisymmetry index
#   analysis    tools/triaxial_analysis.py on a synthetic output folder (a
#               curve with repeated headers and a restart, a dump with a plane
#               band; an old-format curve without sigma/(F0/A)): start ratio,
#               window means, last 1 %, Mohr-Coulomb angles, linear and log
#               sections
#   ensemble    tools/triaxial_ensemble.py on three synthetic seed folders
#               (known shapes with block-centred noise, repeated headers, a
#               restart that writes steps again, both column layouts), a
#               folder with runs missing, a half-written last line, the same
#               folder three times: tilt effect, re-rise, ensemble mean and
#               sd, peak, window noise, the rate effect in the first 1 %
#   packing     tools/triaxial_packing.py on a simple cubic lattice: pi/6
#               within the sampling error
#   sample      tools/triaxial_sample.py's own grains: uniform and
#               grain-size-distribution files (by number, by mass) within the
#               Kolmogorov-Smirnov bound, the default unchanged, bad files an ERROR;
#               tools/triaxial_fabric.py on normals of a known anisotropy
#   references  the committed reference outputs: every curve starts at
#               1.00 +- 0.02 with >= 20 points below 0.5 %, the paper-scale
#               and energy runs reach 25 %, no log has "Unused restart file",
#               a lost atom or a capped preparation stage
foreach(_t morphology:3 analysis:6 ensemble:8 packing:1 sample:6 references:3)
  string(REPLACE ":" ";" _tn ${_t})
  list(GET _tn 0 _name)
  list(GET _tn 1 _n)
  if(_n EQUAL 1)
    set(_ran "Ran 1 test.*OK")
  else()
    set(_ran "Ran ${_n} tests.*OK")
  endif()
  membrane_add_lmp_test(triaxial_${_name}
    COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/unittest/triaxial/test_${_name}.py
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/unittest/triaxial
    PASS_REGEX "${_ran}" FAIL_REGEX "FAIL|Error" LABELS "triaxial" TIMEOUT 300)
endforeach()

# deformation  tools/triaxial_deformation.py, the local-deformation-tensor
#              shear-band detector, on synthetic grain sets (7 tests): the
#              cell list against brute force, a uniform affine map (E to
#              1e-10, D2min 0), a rigid rotation (E = 0), a simple-shear
#              slab (the top grains in the band, the plane's inclination,
#              the agreement numbers), no band (uniform strain + noise),
#              Spearman with ties, the command line on written dumps
membrane_add_lmp_test(triaxial_deformation
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/unittest/triaxial/test_deformation.py
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/unittest/triaxial
  PASS_REGEX "Ran 7 tests.*OK" FAIL_REGEX "FAIL|Error" LABELS "triaxial" TIMEOUT 300)

# The confinement paths (examples/paths): undrained and constant mean stress
# at the demo scale to 2 % in a fresh folder of the build tree, checked by
# test_paths.py: the inner volume within 0.1 % of its start (undrained), p within 1 % (meanp),
# sigma_3 >= 0, the first percent as the committed demo references (q/p
# within 0.02); the stress-controlled platen (load stress) to its run-away:
# sigma_1 within 1 % of its target, the run-away within 5 % of the
# strain-controlled peak; load cyclic: 5 cycles complete, the accumulated
# strain and hysteresis of each, and an amplitude of 3 sigma0 stopped by a
# clear ERROR; load cyclic with cycle strain: 5 strain cycles between 0.5 and
# 1 %, each loop closed and dissipating, then on to 2 %; elo above ehi an ERROR;
# path custom: sigma_3 follows its formula, below 0 it stops with an ERROR, as
# a sigma_c <= 0 does, and an mnode_scale <= 0; the undrained run launched
# again with another option is an ERROR of run.sh (it would continue the
# restart as another test)
membrane_add_lmp_test(triaxial_paths
  COMMAND bash -c "rm -rf ${CMAKE_BINARY_DIR}/triaxial-paths && export BASE=${CMAKE_BINARY_DIR}/triaxial-paths STRAIN=0.02 && bash ${CMAKE_SOURCE_DIR}/examples/paths/run.sh undrained demo ${LMP} && ! RUNVARS='-var Kservo 1e7' bash ${CMAKE_SOURCE_DIR}/examples/paths/run.sh undrained demo ${LMP} > ${CMAKE_BINARY_DIR}/triaxial-paths/rerun.log 2>&1 && grep -q 'ERROR: run.sh: .*restart.run_c was made with the options' ${CMAKE_BINARY_DIR}/triaxial-paths/rerun.log && bash ${CMAKE_SOURCE_DIR}/examples/paths/run.sh meanp demo ${LMP} && STRAIN=0.10 bash ${CMAKE_SOURCE_DIR}/examples/paths/run.sh stress demo ${LMP} && bash ${CMAKE_SOURCE_DIR}/examples/paths/run.sh cyclic demo ${LMP} && bash ${CMAKE_SOURCE_DIR}/examples/paths/run.sh cyclic-strain demo ${LMP} && S3FORMULA='500*(1+0.2*sin(2*PI*step*dt/0.5))' bash ${CMAKE_SOURCE_DIR}/examples/paths/run.sh custom demo ${LMP} && mkdir -p ${CMAKE_BINARY_DIR}/triaxial-paths/neg ${CMAKE_BINARY_DIR}/triaxial-paths/sigc && cp -r ${CMAKE_BINARY_DIR}/triaxial-paths/out-prep-demo ${CMAKE_BINARY_DIR}/triaxial-paths/neg/ && cp -r ${CMAKE_BINARY_DIR}/triaxial-paths/out-prep-demo ${CMAKE_BINARY_DIR}/triaxial-paths/sigc/ && ! BASE=${CMAKE_BINARY_DIR}/triaxial-paths/neg S3FORMULA='500-1e5*step*dt' bash ${CMAKE_SOURCE_DIR}/examples/paths/run.sh custom demo ${LMP} && ! BASE=${CMAKE_BINARY_DIR}/triaxial-paths/sigc RUNVARS='-var sigma_c -5' bash ${CMAKE_SOURCE_DIR}/examples/paths/run.sh strain demo ${LMP} && mkdir -p ${CMAKE_BINARY_DIR}/triaxial-paths/mneg && cp -r ${CMAKE_BINARY_DIR}/triaxial-paths/out-prep-demo ${CMAKE_BINARY_DIR}/triaxial-paths/mneg/ && ! BASE=${CMAKE_BINARY_DIR}/triaxial-paths/mneg RUNVARS='-var mnode_scale -1' bash ${CMAKE_SOURCE_DIR}/examples/paths/run.sh strain demo ${LMP} && grep -q 'ERROR: in.run: mnode_scale must be > 0' ${CMAKE_BINARY_DIR}/triaxial-paths/mneg/out-strain-demo/log.run_c && mkdir -p ${CMAKE_BINARY_DIR}/triaxial-paths/bad && cp -r ${CMAKE_BINARY_DIR}/triaxial-paths/out-prep-demo ${CMAKE_BINARY_DIR}/triaxial-paths/bad/ && ! BASE=${CMAKE_BINARY_DIR}/triaxial-paths/bad RUNVARS='-var elo 0.02' bash ${CMAKE_SOURCE_DIR}/examples/paths/run.sh cyclic-strain demo ${LMP} && mkdir -p ${CMAKE_BINARY_DIR}/triaxial-paths/big && cp -r ${CMAKE_BINARY_DIR}/triaxial-paths/out-prep-demo ${CMAKE_BINARY_DIR}/triaxial-paths/big/ && ! BASE=${CMAKE_BINARY_DIR}/triaxial-paths/big RUNVARS='-var chi 3.0' bash ${CMAKE_SOURCE_DIR}/examples/paths/run.sh cyclic demo ${LMP} && /usr/bin/python3 ${CMAKE_SOURCE_DIR}/unittest/triaxial/test_paths.py ${CMAKE_BINARY_DIR}/triaxial-paths"
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/examples/paths
  PASS_REGEX "Ran 11 tests.*OK" FAIL_REGEX "FAIL|Error|ERROR|nan|Lost atoms|Unused restart file" LABELS "triaxial;demo" TIMEOUT 900)
set_tests_properties(triaxial_paths PROPERTIES PROCESSORS 2)

# Rolling resistance (examples/triaxial/in.pair, -var rolling sds): a demo
# sample prepared and run to 1 % with it, the rolling sub-model in the law of
# the pair and the platens, the void ratio's start, and a run with another
# rolling than the preparation's stopped by a clear ERROR (test_rolling.py)
membrane_add_lmp_test(triaxial_rolling
  COMMAND bash -c "rm -rf ${CMAKE_BINARY_DIR}/triaxial-rolling && export BASE=${CMAKE_BINARY_DIR}/triaxial-rolling STRAIN=0.01 && PREPVARS='-var rolling sds' bash ${CMAKE_SOURCE_DIR}/examples/paths/run.sh strain demo ${LMP} && mkdir -p ${CMAKE_BINARY_DIR}/triaxial-rolling/none && cp -r ${CMAKE_BINARY_DIR}/triaxial-rolling/out-prep-demo ${CMAKE_BINARY_DIR}/triaxial-rolling/none/ && ! BASE=${CMAKE_BINARY_DIR}/triaxial-rolling/none RUNVARS='-var rolling none' bash ${CMAKE_SOURCE_DIR}/examples/paths/run.sh strain demo ${LMP} && /usr/bin/python3 ${CMAKE_SOURCE_DIR}/unittest/triaxial/test_rolling.py ${CMAKE_BINARY_DIR}/triaxial-rolling"
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/examples/paths
  PASS_REGEX "Ran 3 tests.*OK" FAIL_REGEX "FAIL|Error|ERROR|nan|Lost atoms|Unused restart file" LABELS "triaxial;demo" TIMEOUT 900)
set_tests_properties(triaxial_rolling PROPERTIES PROCESSORS 2)
