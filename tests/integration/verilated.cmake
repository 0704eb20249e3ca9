# Registers through the FPGA cores Verilated from hw/rtl (docs/scenario-format.md,
# `emulator`): the spindle's closed loop records the same on the cores as on the C++
# emulators; a core the build cannot run is refused before the run, with how to build it.
set(verilated_scenarios ${CMAKE_CURRENT_SOURCE_DIR}/scenarios)
set(verilated_refused ${CMAKE_CURRENT_SOURCE_DIR}/integration/verilated_refused.sh $<TARGET_FILE:cadmus>)
if(TARGET cadmus_verilated_models)
  add_test(NAME scenario_verilated_same_run
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/verilated_same_run.sh $<TARGET_FILE:cadmus>
            ${verilated_scenarios} ${CMAKE_CURRENT_BINARY_DIR}/verilated-runs ${PLANT_CACHE} ${CADMUS_PYTHON})
  set_tests_properties(scenario_verilated_same_run PROPERTIES LABELS "integration;hw" TIMEOUT 300)
  add_test(NAME scenario_verilated_period_not_built
    COMMAND ${verilated_refused} ${verilated_scenarios}/verilated_period_not_built.yaml
            "10:74: register 0, emulator: verilated: this build's Verilated pwm_receiver has PWM periods of"
            ${PLANT_CACHE})
  set_tests_properties(scenario_verilated_period_not_built PROPERTIES LABELS "integration;hw")
else()
  # Never run on the C++ classes instead: the scenario asked for the chip's logic.
  add_test(NAME scenario_verilated_no_cores
    COMMAND ${verilated_refused} ${verilated_scenarios}/spindle_verilated.yaml
            "10:62: register 0, emulator: verilated: this build has no Verilated cores: configure with Verilator installed"
            ${PLANT_CACHE})
  set_tests_properties(scenario_verilated_no_cores PROPERTIES LABELS integration)
endif()
