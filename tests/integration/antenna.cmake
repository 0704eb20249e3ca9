# The antenna plant's models (SPEC section 4): the satellite's geometry against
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
