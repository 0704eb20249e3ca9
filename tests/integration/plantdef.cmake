# Plant definitions end to end: build, run, compile errors, the spindle's two
# forms against scipy. Compiled plants go to a cache inside the build tree.
set(PLANT_CACHE ${CMAKE_CURRENT_BINARY_DIR}/plant-cache)
set(SPINDLE_OUT ${CMAKE_CURRENT_BINARY_DIR}/spindle-validation)
set(PLANT_ENV CADMUS_CACHE_DIR=${PLANT_CACHE})

add_test(NAME plantdef_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/plantdef_cli.sh $<TARGET_FILE:cadmus>
          ${CMAKE_CURRENT_SOURCE_DIR}/plantdef ${CMAKE_CURRENT_BINARY_DIR}/plantdef-cli)
set_tests_properties(plantdef_cli PROPERTIES LABELS integration)

file(MAKE_DIRECTORY ${SPINDLE_OUT})
add_test(NAME spindle_reference_scipy
  COMMAND ${CADMUS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/reference/spindle_reference.py
          ${SPINDLE_OUT}/reference.csv 20 30)
add_test(NAME spindle_run_ode
  COMMAND $<TARGET_FILE:cadmus> run ${PROJECT_SOURCE_DIR}/scenarios/spindle/spindle_ode.yaml
          --offline --duration 20 --set torque_command=30 --quiet --record ${SPINDLE_OUT}/ode.csv)
add_test(NAME spindle_run_ccde
  COMMAND $<TARGET_FILE:cadmus> run ${PROJECT_SOURCE_DIR}/scenarios/spindle/spindle_ccde.yaml
          --offline --duration 20 --set torque_command=30 --quiet --record ${SPINDLE_OUT}/ccde.csv)
add_test(NAME spindle_validation
  COMMAND ${CADMUS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/reference/spindle_compare.py
          ${SPINDLE_OUT}/reference.csv ${SPINDLE_OUT}/ode.csv ${SPINDLE_OUT}/ccde.csv)
# 20,000 DOP853 solves in Python: the slowest reference, labelled so.
set_tests_properties(spindle_reference_scipy PROPERTIES FIXTURES_SETUP spindle_runs
  LABELS "integration;slow")
set_tests_properties(spindle_run_ode spindle_run_ccde PROPERTIES FIXTURES_SETUP spindle_runs
  ENVIRONMENT ${PLANT_ENV} LABELS integration)
set_tests_properties(spindle_validation PROPERTIES FIXTURES_REQUIRED spindle_runs
  LABELS integration)

add_test(NAME scenario_bad_files
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/scenario_bad.sh $<TARGET_FILE:cadmus>
          ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/bad ${PLANT_CACHE})
set_tests_properties(scenario_bad_files PROPERTIES LABELS integration)

add_test(NAME record_sigkill_run
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/record_sigkill.sh $<TARGET_FILE:cadmus>
          ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/spindle_realtime_long.yaml ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(record_sigkill_run PROPERTIES LABELS "integration;slow" TIMEOUT 60)

# docs/scenario-format.md's complete example is a valid scenario.
add_test(NAME docs_example_scenario
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/docs_example_scenario.sh $<TARGET_FILE:cadmus>
          ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/tests/docs-example)
set_tests_properties(docs_example_scenario PROPERTIES LABELS integration
  ENVIRONMENT "CADMUS_CACHE_DIR=${PROJECT_BINARY_DIR}/tests/plant-cache")

# The live CSV of a run is its log's CSV export, byte for byte; .mat and .dat
# recordings are exported when the run ends (docs/recording.md).
add_test(NAME record_same_bytes
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/record_same_bytes.sh $<TARGET_FILE:cadmus>
          ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/spindle_offline_everything.yaml
          ${PROJECT_BINARY_DIR}/tests/record-same-bytes ${CADMUS_PYTHON})
set_tests_properties(record_same_bytes PROPERTIES LABELS integration
  ENVIRONMENT "CADMUS_CACHE_DIR=${PROJECT_BINARY_DIR}/tests/plant-cache")
