# The benchmarks' scene helpers (bench/triaxial_scene.py, bench/accuracy):
# a prepared sample's compressions get its scale, stored runs are reused,
# tshare runs are stored apart,
# the accuracy plan lists every run once, the scaling benchmark's real scene
# and its projection, the membrane's paper-scale case (no LAMMPS; about 1 s).
membrane_add_lmp_test(bench_scene
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/unittest/bench/test_bench_scene.py
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/unittest/bench
  PASS_REGEX "Ran 14 tests.*OK" FAIL_REGEX "FAIL|Error" LABELS "bench" TIMEOUT 120)
