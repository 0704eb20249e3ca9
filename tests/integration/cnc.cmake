# The 3-axis CNC scenario (scenarios/cnc, thesis chapter 6): the sample part under
# the heavy load with backlash, run over a real pty in lockstep with
# cadmus_cnc_axis_controller, then checked by an independent Python reading of
# the G-code path and against the reference figures of the README's table.
# The scenario is copied into the build tree with its cutting forces made there
# by `cadmus cutting-forces`, so the source tree's scenarios/cnc/forces/ is
# neither needed nor touched.
set(cnc_out ${PROJECT_BINARY_DIR}/tests/cnc)
set(cnc_src ${PROJECT_SOURCE_DIR}/scenarios/cnc)
file(MAKE_DIRECTORY ${cnc_out})

add_test(NAME cnc_prepare
  COMMAND ${CMAKE_COMMAND} -E copy ${cnc_src}/cnc_3axis.yaml ${cnc_src}/scenario_part_heavy.yaml
          ${cnc_src}/sample_part.ngc ${cnc_out})
set_tests_properties(cnc_prepare PROPERTIES FIXTURES_SETUP cnc_prepare LABELS integration)
add_test(NAME cnc_cutting_forces
  COMMAND $<TARGET_FILE:cadmus> cutting-forces --load heavy --out-dir ${cnc_out}/forces)
set_tests_properties(cnc_cutting_forces PROPERTIES FIXTURES_REQUIRED cnc_prepare
  FIXTURES_SETUP cnc_forces LABELS integration)

add_test(NAME cnc_part_heavy_run
  COMMAND $<TARGET_FILE:cadmus> run scenario_part_heavy.yaml --record ${cnc_out}/heavy_backlash_on.csv
  WORKING_DIRECTORY ${cnc_out})
set_tests_properties(cnc_part_heavy_run PROPERTIES FIXTURES_REQUIRED cnc_forces
  FIXTURES_SETUP cnc_run ENVIRONMENT CADMUS_CACHE_DIR=${PROJECT_BINARY_DIR}/tests/plant-cache
  PASS_REGULAR_EXPRESSION "run finished" LABELS integration)

add_test(NAME cnc_part_heavy_check
  COMMAND ${CADMUS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/reference/cnc_check_run.py
          ${cnc_out}/heavy_backlash_on.csv ${cnc_src}/sample_part.ngc
          ${CMAKE_CURRENT_SOURCE_DIR}/reference/cnc_reference_heavy.json)
set_tests_properties(cnc_part_heavy_check PROPERTIES FIXTURES_REQUIRED cnc_run
  LABELS integration)
