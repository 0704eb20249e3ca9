# Disturbance sources (thesis sections 6.2.2 and 6.3.1): checks against numpy.
# Outputs go under ${PROJECT_BINARY_DIR}/tests/disturbance; the unit test
# binaries find them there through CADMUS_BINARY_DIR.
set(disturbance_out ${PROJECT_BINARY_DIR}/tests/disturbance)

# numpy writes a float32 file of awkward values and their bit patterns; the
# C++ reader's test Float32FileFromNumpy.ReadsEveryBitPattern compares them.
add_test(NAME disturbance_numpy_float32_file
  COMMAND ${CADMUS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/reference/disturbance_float32_numpy.py
          ${disturbance_out}/numpy_float32)
set_tests_properties(disturbance_numpy_float32_file PROPERTIES
  FIXTURES_SETUP disturbance_numpy_float32 LABELS integration)

# That test is discovered from its binary at build time, so its name is not
# known here; this file, read by ctest after the discovered tests, attaches
# the fixture to it.
set(disturbance_test_props ${CMAKE_CURRENT_BINARY_DIR}/disturbance_test_properties.cmake)
file(WRITE ${disturbance_test_props}
  "set_tests_properties(Float32FileFromNumpy.ReadsEveryBitPattern PROPERTIES\n"
  "  FIXTURES_REQUIRED disturbance_numpy_float32)\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${disturbance_test_props})

# `cadmus cutting-forces` writes the three axes' files into a fresh folder per
# load; the independent numpy checker recomputes eqs. 6.15-6.17 and compares.
foreach(load light medium heavy)
  set(dir ${disturbance_out}/cutting_forces_${load})
  add_test(NAME disturbance_cutting_forces_${load}_clean
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${dir})
  set_tests_properties(disturbance_cutting_forces_${load}_clean PROPERTIES
    FIXTURES_SETUP disturbance_cutting_${load}_clean LABELS integration)
  add_test(NAME disturbance_cutting_forces_${load}_generate
    COMMAND $<TARGET_FILE:cadmus> cutting-forces --load ${load} --duration 30 --step 0.001
            --out-dir ${dir})
  set_tests_properties(disturbance_cutting_forces_${load}_generate PROPERTIES
    FIXTURES_REQUIRED disturbance_cutting_${load}_clean
    FIXTURES_SETUP disturbance_cutting_${load} LABELS integration)
  add_test(NAME disturbance_cutting_forces_${load}_check
    COMMAND ${CADMUS_PYTHON}
            ${CMAKE_CURRENT_SOURCE_DIR}/reference/disturbance_check_cutting_forces.py
            ${dir} ${load} 30 0.001)
  set_tests_properties(disturbance_cutting_forces_${load}_check PROPERTIES
    FIXTURES_REQUIRED disturbance_cutting_${load} LABELS integration)
endforeach()

# A step that does not divide the duration is refused: exit status 1 (the
# first test) with a message naming the problem (the second; a pass regular
# expression makes ctest ignore the exit status, hence two tests).
foreach(check exit message)
  add_test(NAME disturbance_cutting_forces_refuses_bad_step_${check}
    COMMAND $<TARGET_FILE:cadmus> cutting-forces --load light --step 0.0007
            --out-dir ${disturbance_out}/cutting_forces_refused)
endforeach()
set_tests_properties(disturbance_cutting_forces_refuses_bad_step_exit PROPERTIES
  WILL_FAIL TRUE LABELS integration)
set_tests_properties(disturbance_cutting_forces_refuses_bad_step_message PROPERTIES
  PASS_REGULAR_EXPRESSION "cadmus: error: cutting force record: duration 30 s must be a positive whole number of steps"
  LABELS integration)
