# Analytic DEM benchmarks of the contact law (issue 22): Chung & Ooi 2011
# tests 1-6, MFiX DEM01-02/DEM04, LAMMPS upstream unittest/granular's
# analytic models, for this package's law through fix wall/gran, fix platen,
# pair_style gran/fazekas/history and pair_style granular, with the stable
# and the literal tangential dashpot.  unittest/analytic/check_analytic.py
# runs build/lmp on unittest/analytic/in.impact and compares every figure
# with its reference; the tolerances and their reasons are next to each
# figure there, the list is in doc/hardening.rst (Analytic DEM benchmarks).
#
# One test per case, analytic_<case>: passes on the script's line
# "ANALYTIC <case>: all N figures pass" and fails on any figure's FAIL, a
# Python traceback or a LAMMPS run's ERROR.  About 1-2 s each, 16 cases,
# about 25 s in all on one idle core.
#
# analytic_fails_*: the same script with a wrong reference (--ref) or a
# wrong law in the runs (--run); they pass only when the script reports
# failed figures (its summary line "... K of N figures FAIL"), so the suite
# shows that the figures can fail:
#   ref_mu   oblique_platen_stable with mu = 0.45 in the references: every
#            sliding figure (|J_t/J_n| = mu, the rigid-body rebound and spin,
#            the continuous law's) and the Psi2 = Psi1 - 7 branch fail, the
#            normal restitution passes;
#   ref_kn   normal_wallgran with kn = 1.1e6 in the references: duration,
#            peak overlap and the damped restitution fail;
#   run_gt0  roll_platen_literal run without the tangential dashpot: the
#            time to rolling and the final speed and spin fail (the rolling
#            state is reached through the dashpot), the sliding phase's
#            decelerations pass.
set(_adir ${CMAKE_CURRENT_LIST_DIR})
set(MEMBRANE_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with numpy for the tests and tools")
set(_analytic ${MEMBRANE_PYTHON} ${_adir}/check_analytic.py --lmp ${LMP})

foreach(_case normal_wallgran normal_platen normal_pair normal_granular
              oblique_wallgran_stable oblique_wallgran_literal
              oblique_platen_stable oblique_platen_literal
              slide_pair_stable slide_pair_literal slide_granular_stable slide_granular_literal
              roll_wallgran_stable roll_wallgran_literal roll_platen_stable roll_platen_literal)
  membrane_add_lmp_test(analytic_${_case}
    COMMAND ${_analytic} --case ${_case}
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
    PASS_REGEX "ANALYTIC ${_case}: all [0-9]+ figures pass"
    FAIL_REGEX "FAIL|Traceback|ERROR" LABELS "analytic" TIMEOUT 120)
endforeach()

foreach(_t ref_mu:oblique_platen_stable:--ref:mu=0.45
           ref_kn:normal_wallgran:--ref:kn=1.1e6
           run_gt0:roll_platen_literal:--run:gt=0)
  string(REPLACE ":" ";" _tl ${_t})
  list(GET _tl 0 _name)
  list(GET _tl 1 _case)
  list(GET _tl 2 _opt)
  list(GET _tl 3 _val)
  membrane_add_lmp_test(analytic_fails_${_name}
    COMMAND ${_analytic} --case ${_case} ${_opt} ${_val}
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
    PASS_REGEX "ANALYTIC ${_case}: [0-9]+ of [0-9]+ figures FAIL"
    FAIL_REGEX "Traceback|ERROR|all [0-9]+ figures pass" LABELS "analytic" TIMEOUT 120)
endforeach()
