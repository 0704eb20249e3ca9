# The spindle scenario (thesis chapter 5, scenarios/spindle/README.md): each controller's
# scenario run over a pty in lockstep through the PWM and encoder emulators, then the
# recordings checked against independently recomputed loops and the table's claims.
set(spindle_out ${PROJECT_BINARY_DIR}/tests/spindle-controllers)
set(spindle_controllers pid pid_ccde sliding_mode hysteresis fuzzy)
set(spindle_checked "")
# A fresh folder each run, so that the checks never read an earlier run's recordings.
add_test(NAME spindle_clean
  COMMAND sh -c "rm -rf '${spindle_out}' && mkdir -p '${spindle_out}'")
set_tests_properties(spindle_clean PROPERTIES FIXTURES_SETUP spindle_clean LABELS integration)
foreach(c ${spindle_controllers})
  add_test(NAME spindle_run_${c}
    COMMAND $<TARGET_FILE:cadmus> run ${PROJECT_SOURCE_DIR}/scenarios/spindle/scenario_${c}.yaml
            --record ${spindle_out}/${c}.csv --score-json ${spindle_out}/${c}.score.json)
  set_tests_properties(spindle_run_${c} PROPERTIES FIXTURES_SETUP spindle_${c}
    FIXTURES_REQUIRED spindle_clean
    ENVIRONMENT CADMUS_CACHE_DIR=${PROJECT_BINARY_DIR}/tests/plant-cache LABELS integration)
  list(APPEND spindle_fixtures spindle_${c})
  list(APPEND spindle_checked ${c}=${spindle_out}/${c}.csv)
endforeach()
add_test(NAME spindle_controllers_reference
  COMMAND ${CADMUS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/reference/spindle_controllers_reference.py
          ${spindle_checked})
set_tests_properties(spindle_controllers_reference PROPERTIES
  FIXTURES_REQUIRED "${spindle_fixtures}" LABELS integration)
add_test(NAME spindle_comparison_table
  COMMAND ${CADMUS_PYTHON} ${PROJECT_SOURCE_DIR}/scenarios/spindle/compare_controllers.py
          --json ${spindle_out}/table.json ${spindle_checked})
set_tests_properties(spindle_comparison_table PROPERTIES
  FIXTURES_REQUIRED "${spindle_fixtures}" LABELS integration)
