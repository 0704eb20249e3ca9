# The antenna and CNC plants against independent DOP853 solutions of their
# equations (docs/validation.md; cnc is cnc_3axis_backlash.yaml): each test
# builds the plant at its own
# step and at h/2 (smooth run) and h/2, h/4, h/8 (run with contact, stick-slip
# and limits), runs them offline, integrates the reference in Python and
# checks the differences against bounds derived from RK4's order.
set(validation_out ${CMAKE_CURRENT_BINARY_DIR}/plant-validation)
foreach(plant antenna cnc cnc_3axis cnc_axis_x_backlash cnc_axis_x_rigid)
  add_test(NAME ${plant}_validation_dop853
    COMMAND ${CADMUS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/reference/plant_validation.py ${plant}
            $<TARGET_FILE:cadmus> ${PROJECT_SOURCE_DIR} ${validation_out}/${plant})
  # Compiling the plant variants on the first run takes most of the time.
  set_tests_properties(${plant}_validation_dop853 PROPERTIES LABELS integration TIMEOUT 300
    ENVIRONMENT CADMUS_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/plant-cache)
endforeach()

# The satellite angles a whole pass records, against antenna_satellite.py's
# numpy geometry.
add_test(NAME antenna_pass_record_numpy
  COMMAND ${CADMUS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/reference/antenna_pass_check.py
          $<TARGET_FILE:cadmus> ${PROJECT_SOURCE_DIR} ${validation_out}/antenna-pass)
set_tests_properties(antenna_pass_record_numpy PROPERTIES LABELS integration TIMEOUT 120
  ENVIRONMENT CADMUS_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/plant-cache)
