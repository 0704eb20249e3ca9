# The browser monitor end to end (docs/monitor.md): a real plant stepped in real time
# with a MonitorServer (browser/monitor_fixture.cpp), and headless Chromium driven by
# playwright-core (browser/monitor.test.mjs) loading the built UI against it. Registered
# only where node, Chromium and the built UI are; the screenshot lands in
# ${PROJECT_BINARY_DIR}/tests/browser.
add_executable(monitor_fixture ${CMAKE_CURRENT_SOURCE_DIR}/browser/monitor_fixture.cpp)
target_link_libraries(monitor_fixture PRIVATE cadmus_all cadmus_warnings)
target_include_directories(monitor_fixture PRIVATE ${PROJECT_SOURCE_DIR}/src)

# The monitor on a run that records nothing still streams the plant's variables.
add_test(NAME monitor_without_recording
  COMMAND ${CADMUS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/integration/monitor_no_record.py
          $<TARGET_FILE:cadmus> ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/spindle_monitor_no_record.yaml)
set_tests_properties(monitor_without_recording PROPERTIES LABELS integration
  ENVIRONMENT "CADMUS_CACHE_DIR=${PROJECT_BINARY_DIR}/tests/plant-cache")

find_program(CADMUS_NODE node)

# The plots' value-axis ticks (web/src/ticks.js), pure functions under node's own test runner.
if(CADMUS_NODE)
  add_test(NAME web_ticks
    COMMAND ${CADMUS_NODE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/web/ticks.test.mjs)
  set_tests_properties(web_ticks PROPERTIES LABELS unit)
  # The scope's trigger (web/src/scope/trigger.js) on decimated frames.
  add_test(NAME web_trigger
    COMMAND ${CADMUS_NODE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/web/trigger.test.mjs)
  set_tests_properties(web_trigger PROPERTIES LABELS unit)
endif()
find_program(CADMUS_CHROMIUM NAMES chromium chromium-browser PATHS /usr/bin)
if(NOT CADMUS_NODE OR NOT CADMUS_CHROMIUM OR NOT TARGET cadmus_web)
  message(STATUS "browser tests skipped: need node (${CADMUS_NODE}), chromium (${CADMUS_CHROMIUM}) "
                 "and npm to build the UI")
  return()
endif()

set(browser_out ${PROJECT_BINARY_DIR}/tests/browser)
file(MAKE_DIRECTORY ${browser_out})
add_test(NAME browser_monitor
  COMMAND ${CADMUS_NODE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/browser/monitor.test.mjs)
set_tests_properties(browser_monitor PROPERTIES
  LABELS browser
  TIMEOUT 300
  ENVIRONMENT "CADMUS_FIXTURE=$<TARGET_FILE:monitor_fixture>;CADMUS_PLANT_YAML=${PROJECT_SOURCE_DIR}/scenarios/spindle/spindle_ode.yaml;CADMUS_PLANT_CACHE=${PROJECT_BINARY_DIR}/tests/plant-cache;CADMUS_WEB_ROOT=${CADMUS_WEB_ROOT};CADMUS_NODE_MODULES=${CADMUS_WEB_NODE_MODULES};CADMUS_CHROMIUM=${CADMUS_CHROMIUM};CADMUS_BROWSER_OUT=${browser_out}")

# The antenna demo (`make run`) with the real controller over a pty, watched in Chromium.
add_test(NAME browser_antenna_demo
  COMMAND ${CADMUS_NODE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/browser/antenna.test.mjs)
set_tests_properties(browser_antenna_demo PROPERTIES
  LABELS "browser;slow"
  TIMEOUT 300
  ENVIRONMENT "CADMUS_EXE=$<TARGET_FILE:cadmus>;CADMUS_ANTENNA_SCENARIO=${PROJECT_SOURCE_DIR}/scenarios/antenna/antenna_lockstep_pty.yaml;CADMUS_CACHE_DIR=${PROJECT_BINARY_DIR}/tests/plant-cache;CADMUS_NODE_MODULES=${CADMUS_WEB_NODE_MODULES};CADMUS_CHROMIUM=${CADMUS_CHROMIUM};CADMUS_BROWSER_OUT=${browser_out};PATH=${PROJECT_BINARY_DIR}/firmware:$ENV{PATH}")

# The CNC part (the build-tree scenario and forces of cnc.cmake) watched in Chromium.
add_test(NAME browser_cnc_part
  COMMAND ${CADMUS_NODE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/browser/cnc.test.mjs)
set_tests_properties(browser_cnc_part PROPERTIES
  LABELS browser
  TIMEOUT 300
  FIXTURES_REQUIRED cnc_forces
  ENVIRONMENT "CADMUS_EXE=$<TARGET_FILE:cadmus>;CADMUS_CNC_DIR=${PROJECT_BINARY_DIR}/tests/cnc;CADMUS_CACHE_DIR=${PROJECT_BINARY_DIR}/tests/plant-cache;CADMUS_NODE_MODULES=${CADMUS_WEB_NODE_MODULES};CADMUS_CHROMIUM=${CADMUS_CHROMIUM};CADMUS_BROWSER_OUT=${browser_out};PATH=${PROJECT_BINARY_DIR}/firmware:$ENV{PATH}")

# The page's layout at 1280x720 and 1920x1080 (no overlap), and the scope tools (cursors,
# legends, export, filter, trigger) against the fixture; screenshots in ${browser_out}/screenshots.
set(fixture_env "CADMUS_FIXTURE=$<TARGET_FILE:monitor_fixture>;CADMUS_PLANT_YAML=${PROJECT_SOURCE_DIR}/scenarios/spindle/spindle_ode.yaml;CADMUS_PLANT_CACHE=${PROJECT_BINARY_DIR}/tests/plant-cache;CADMUS_WEB_ROOT=${CADMUS_WEB_ROOT};CADMUS_NODE_MODULES=${CADMUS_WEB_NODE_MODULES};CADMUS_CHROMIUM=${CADMUS_CHROMIUM};CADMUS_BROWSER_OUT=${browser_out}")
add_test(NAME browser_layout
  COMMAND ${CADMUS_NODE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/browser/layout.test.mjs)
set_tests_properties(browser_layout PROPERTIES LABELS browser TIMEOUT 300
  ENVIRONMENT "${fixture_env};CADMUS_EXE=$<TARGET_FILE:cadmus>;CADMUS_ANTENNA_SCENARIO=${PROJECT_SOURCE_DIR}/scenarios/antenna/antenna_lockstep_pty.yaml;CADMUS_CACHE_DIR=${PROJECT_BINARY_DIR}/tests/plant-cache;PATH=${PROJECT_BINARY_DIR}/firmware:$ENV{PATH}")
add_test(NAME browser_scope
  COMMAND ${CADMUS_NODE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/browser/scope.test.mjs)
set_tests_properties(browser_scope PROPERTIES LABELS browser TIMEOUT 300 ENVIRONMENT "${fixture_env}")

# The trigger catching a sensor bias injected from the page in a real `cadmus run`.
add_test(NAME browser_scope_fault
  COMMAND ${CADMUS_NODE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/browser/scope_fault.test.mjs)
set_tests_properties(browser_scope_fault PROPERTIES
  LABELS browser
  TIMEOUT 300
  ENVIRONMENT "CADMUS_EXE=$<TARGET_FILE:cadmus>;CADMUS_SCOPE_FAULT_SCENARIO=${CMAKE_CURRENT_SOURCE_DIR}/scenarios/spindle_scope_fault.yaml;CADMUS_CACHE_DIR=${PROJECT_BINARY_DIR}/tests/plant-cache;CADMUS_NODE_MODULES=${CADMUS_WEB_NODE_MODULES};CADMUS_CHROMIUM=${CADMUS_CHROMIUM};CADMUS_BROWSER_OUT=${browser_out};PATH=${PROJECT_BINARY_DIR}/firmware:$ENV{PATH}")

# Replay (`cadmus view`): an antenna pass and the CNC part recorded by real runs, opened,
# scrubbed, played and zoomed in Chromium; screenshots at both window sizes.
add_test(NAME browser_replay
  COMMAND ${CADMUS_NODE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/browser/replay.test.mjs)
set_tests_properties(browser_replay PROPERTIES
  LABELS browser
  TIMEOUT 600
  FIXTURES_REQUIRED cnc_forces
  ENVIRONMENT "CADMUS_EXE=$<TARGET_FILE:cadmus>;CADMUS_ANTENNA_SCENARIO=${PROJECT_SOURCE_DIR}/scenarios/antenna/antenna_lockstep_pty.yaml;CADMUS_CNC_DIR=${PROJECT_BINARY_DIR}/tests/cnc;CADMUS_CACHE_DIR=${PROJECT_BINARY_DIR}/tests/plant-cache;CADMUS_NODE_MODULES=${CADMUS_WEB_NODE_MODULES};CADMUS_CHROMIUM=${CADMUS_CHROMIUM};CADMUS_BROWSER_OUT=${browser_out};PATH=${PROJECT_BINARY_DIR}/firmware:$ENV{PATH}")
