# The antenna plant's models (thesis section 4.3): the satellite's geometry against
# an independent numpy computation. The file goes under
# ${PROJECT_BINARY_DIR}/tests/antenna, where test_antenna_satellite reads it.
set(antenna_out ${PROJECT_BINARY_DIR}/tests/antenna)

add_test(NAME antenna_satellite_numpy
  COMMAND ${CADMUS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/reference/antenna_satellite.py
          ${antenna_out}/satellite_numpy.txt)
set_tests_properties(antenna_satellite_numpy PROPERTIES
  FIXTURES_SETUP antenna_satellite_numpy LABELS integration)

# The gtest case is discovered from its binary at build time; this file, read
# by ctest after the discovered tests, attaches the fixture to it.
set(antenna_test_props ${CMAKE_CURRENT_BINARY_DIR}/antenna_test_properties.cmake)
file(WRITE ${antenna_test_props}
  "set_tests_properties(SatelliteAgainstNumpy.AnglesRisePhaseAndSetTimeAgree PROPERTIES\n"
  "  FIXTURES_REQUIRED antenna_satellite_numpy)\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${antenna_test_props})

# The antenna scenario's reference result: the pass over a pty in lockstep with
# the reference controller, cadmus grade, one-axis mode, a 10 ms period.
add_test(NAME antenna_pass_reference
  COMMAND ${CADMUS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/integration/antenna_pass.py
          $<TARGET_FILE:cadmus> ${PROJECT_SOURCE_DIR}/scenarios ${PROJECT_BINARY_DIR}/tests/antenna/pass)
set_tests_properties(antenna_pass_reference PROPERTIES LABELS "integration;slow"
  ENVIRONMENT "CADMUS_CACHE_DIR=${PROJECT_BINARY_DIR}/tests/antenna/cache;PATH=${PROJECT_BINARY_DIR}/firmware:$ENV{PATH}"
  TIMEOUT 900)

# The end-of-run score against the analytic spindle solution.
add_test(NAME scenario_score_analytic
  COMMAND ${CADMUS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/integration/score_check.py
          $<TARGET_FILE:cadmus> ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/spindle_score.yaml
          ${PROJECT_BINARY_DIR}/tests/score.json)
set_tests_properties(scenario_score_analytic PROPERTIES LABELS integration
  ENVIRONMENT "CADMUS_CACHE_DIR=${PROJECT_BINARY_DIR}/tests/score-cache")
