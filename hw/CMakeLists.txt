# The thesis's FPGA system (chapter 5) in Verilog: cores under rtl/, the iCEBreaker
# top level under board/, Verilator testbenches under tests/ (hw/README.md).
# Without Verilator (tools/setup.sh installs it) the hardware tests are skipped.
find_package(verilator HINTS $ENV{VERILATOR_ROOT} /usr/share/verilator QUIET)
if(NOT verilator_FOUND)
  message(STATUS "hw: Verilator not found, hardware tests skipped (tools/setup.sh installs it)")
  return()
endif()

set(HW_RTL ${CMAKE_CURRENT_SOURCE_DIR}/rtl)
if(NOT BUILD_TESTING)
  return()
endif()
find_package(GTest REQUIRED)
include(GoogleTest)
set(HW_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated)
# The spindle solver's constants, computed by Cadmus's discretiser from the plant file.
# verilate() runs Verilator once at configure time, and the files it generates depend on
# the constants, so the generator (with the discretiser's two sources) is compiled and
# run here too; the build's own run of it (below) writes the same files again.
set(HW_SPINDLE_PLANT ${PROJECT_SOURCE_DIR}/scenarios/spindle/spindle_ode.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${HW_SPINDLE_PLANT}
  ${CMAKE_CURRENT_SOURCE_DIR}/tools/spindle_coefficients.cpp)
file(MAKE_DIRECTORY ${HW_GENERATED})
try_run(hw_coefficients_ran hw_coefficients_compiled
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tools/spindle_coefficients.cpp
          ${PROJECT_SOURCE_DIR}/src/solve/discretise.cpp
          ${PROJECT_SOURCE_DIR}/src/solve/transfer_function.cpp
  CMAKE_FLAGS "-DINCLUDE_DIRECTORIES=${PROJECT_SOURCE_DIR}/include"
  LINK_LIBRARIES Eigen3::Eigen yaml-cpp
  CXX_STANDARD 20
  COMPILE_OUTPUT_VARIABLE hw_coefficients_compile_log
  RUN_OUTPUT_VARIABLE hw_coefficients_log
  ARGS ${HW_SPINDLE_PLANT} ${HW_GENERATED}/spindle_coefficients.vh
       ${HW_GENERATED}/spindle_coefficients.hpp)
if(NOT hw_coefficients_compiled OR NOT hw_coefficients_ran EQUAL 0)
  message(FATAL_ERROR "hw: the spindle coefficient generator failed:\n"
    "${hw_coefficients_compile_log}\n${hw_coefficients_log}")
endif()
string(STRIP "${hw_coefficients_log}" hw_coefficients_log)
message(STATUS "hw: ${hw_coefficients_log}")
# Width warnings are Verilog's implicit sizing of parameters and are many; the rest of
# -Wall stays on and is fatal.
set(HW_VERILATOR_ARGS -Wall -Wno-WIDTH -Wno-UNUSEDSIGNAL -Wno-UNUSEDPARAM -I${HW_RTL}
  -I${HW_GENERATED} -O3)

# A testbench: gtest + cadmus_all + one verilated top module with parameters.
#   hw_testbench(NAME test_x SOURCE tests/x.cpp TOP module PARAMS -GP=1 ... [EXTRA_RTL ...])
function(hw_testbench)
  cmake_parse_arguments(tb "" "NAME;SOURCE;TOP;PREFIX" "PARAMS;EXTRA_RTL;LIBS;DEFINES" ${ARGN})
  if(NOT tb_PREFIX)
    set(tb_PREFIX V${tb_TOP})
  endif()
  add_executable(${tb_NAME} ${tb_SOURCE})
  target_link_libraries(${tb_NAME} PRIVATE cadmus_all GTest::gtest_main ${tb_LIBS})
  set_source_files_properties(${tb_SOURCE} PROPERTIES COMPILE_OPTIONS "-Wall;-Wextra;-Werror;-Wno-unused-parameter;-Wno-restrict")  # as cadmus_warnings
  target_include_directories(${tb_NAME} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests ${HW_GENERATED})
  target_compile_definitions(${tb_NAME} PRIVATE CADMUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ${tb_DEFINES})
  verilate(${tb_NAME} SOURCES ${HW_RTL}/${tb_TOP}.v ${tb_EXTRA_RTL} TOP_MODULE ${tb_TOP}
    PREFIX ${tb_PREFIX} VERILATOR_ARGS ${HW_VERILATOR_ARGS} ${tb_PARAMS})
  gtest_discover_tests(${tb_NAME} PROPERTIES LABELS hw DISCOVERY_TIMEOUT 30)
endfunction()

# A core given an out-of-range parameter must stop at elaboration with its message.
function(hw_bad_parameter name top param expect)
  add_test(NAME ${name} COMMAND verilator --lint-only -I${HW_RTL} -I${HW_GENERATED} -y ${HW_RTL}
    ${HW_RTL}/${top}.v --top-module ${top} ${param})
  set_tests_properties(${name} PROPERTIES LABELS hw PASS_REGULAR_EXPRESSION "${expect}")
endfunction()

hw_testbench(NAME test_hw_encoder_emulator SOURCE tests/test_encoder_emulator.cpp
  TOP encoder_emulator PARAMS -GTICKS_PER_PERIOD=1000 -GMIN_SPACING=3 -GCOUNTS_PER_REV=4096)
hw_bad_parameter(hw_encoder_rejects_period encoder_emulator -GTICKS_PER_PERIOD=70000
  "TICKS_PER_PERIOD must be in 1..65535")
hw_bad_parameter(hw_encoder_rejects_lines encoder_emulator -GCOUNTS_PER_REV=4098
  "COUNTS_PER_REV must be a multiple of 4")

hw_testbench(NAME test_hw_pwm_receiver SOURCE tests/test_pwm_receiver.cpp
  TOP pwm_receiver PARAMS -GPERIOD_TICKS=1500 EXTRA_RTL ${HW_RTL}/duty_divider.v)
hw_testbench(NAME test_hw_synced_pwm_receiver SOURCE tests/test_synced_pwm_receiver.cpp
  TOP synced_pwm_receiver PARAMS -GPERIOD_TICKS=700 -GSYNC_SOURCE=0
  EXTRA_RTL ${HW_RTL}/duty_divider.v DEFINES HW_SYNC_SOURCE=0)
hw_testbench(NAME test_hw_synced_pwm_receiver_rise SOURCE tests/test_synced_pwm_receiver.cpp
  TOP synced_pwm_receiver PREFIX Vsynced_pwm_receiver_rise PARAMS -GPERIOD_TICKS=700
  -GSYNC_SOURCE=1 EXTRA_RTL ${HW_RTL}/duty_divider.v DEFINES HW_SYNC_SOURCE=1)
hw_bad_parameter(hw_pwm_rejects_period pwm_receiver -GPERIOD_TICKS=0
  "PERIOD_TICKS must be in 1..2\\^20")
hw_bad_parameter(hw_synced_pwm_rejects_source synced_pwm_receiver -GSYNC_SOURCE=2
  "SYNC_SOURCE must be 0")

set(HW_BRIDGE_RTL ${HW_RTL}/uart_rx.v ${HW_RTL}/uart_tx.v ${HW_RTL}/byte_fifo.v)
hw_testbench(NAME test_hw_protoc16_bridge SOURCE tests/test_protoc16_bridge.cpp
  TOP protoc16_bridge PARAMS -GCLKS_PER_BIT=8 -GTIMEOUT_TICKS=2000 EXTRA_RTL ${HW_BRIDGE_RTL})
hw_bad_parameter(hw_bridge_rejects_rate protoc16_bridge -GCLKS_PER_BIT=2
  "CLKS_PER_BIT must be in 4..65535")

# The cores as a scenario's registers get them (src/verilated/) against the C++ classes.
add_executable(test_hw_verilated_lines tests/test_verilated_lines.cpp)
target_link_libraries(test_hw_verilated_lines PRIVATE cadmus_all cadmus_warnings GTest::gtest_main)
target_include_directories(test_hw_verilated_lines PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gtest_discover_tests(test_hw_verilated_lines PROPERTIES LABELS hw DISCOVERY_TIMEOUT 30)

# The same generator in the build: a change of the plant file or the discretiser
# regenerates the constants, and Verilator's dependency list rebuilds the models.
add_executable(hw_spindle_coefficients tools/spindle_coefficients.cpp)
target_link_libraries(hw_spindle_coefficients PRIVATE cadmus_all cadmus_warnings yaml-cpp)
# The generator rewrites its files only when their text changes; the stamp says it ran.
add_custom_command(OUTPUT ${HW_GENERATED}/spindle_coefficients.stamp
  BYPRODUCTS ${HW_GENERATED}/spindle_coefficients.vh ${HW_GENERATED}/spindle_coefficients.hpp
  COMMAND ${CMAKE_COMMAND} -E make_directory ${HW_GENERATED}
  COMMAND hw_spindle_coefficients ${HW_SPINDLE_PLANT} ${HW_GENERATED}/spindle_coefficients.vh
          ${HW_GENERATED}/spindle_coefficients.hpp
  COMMAND ${CMAKE_COMMAND} -E touch ${HW_GENERATED}/spindle_coefficients.stamp
  DEPENDS hw_spindle_coefficients ${HW_SPINDLE_PLANT}
  COMMENT "Spindle solver coefficients from ${HW_SPINDLE_PLANT}")
add_custom_target(hw_generated DEPENDS ${HW_GENERATED}/spindle_coefficients.stamp)

hw_testbench(NAME test_hw_spindle_solver SOURCE tests/test_spindle_solver.cpp TOP spindle_solver)
add_dependencies(test_hw_spindle_solver hw_generated)

set(HW_TOP_RTL ${HW_RTL}/encoder_emulator.v ${HW_RTL}/duty_divider.v ${HW_RTL}/pwm_receiver.v
  ${HW_RTL}/synced_pwm_receiver.v ${HW_BRIDGE_RTL} ${HW_RTL}/protoc16_bridge.v
  ${HW_RTL}/spindle_solver.v)
hw_testbench(NAME test_hw_spindle_hil SOURCE tests/test_spindle_hil.cpp TOP spindle_hil
  PARAMS -GPWM_PERIOD_TICKS=12000 -GENC_TICKS=11900 -GCLKS_PER_BIT=16 -GUART_TIMEOUT_TICKS=5000
  EXTRA_RTL ${HW_TOP_RTL} LIBS cadmus_fw)
add_dependencies(test_hw_spindle_hil hw_generated)
hw_bad_parameter(hw_top_rejects_span spindle_hil -GENC_TICKS=11990
  "ENC_TICKS must leave 64 ticks")

# The bitstream: one command, not in the default build (about a minute):
#   cmake --build build --target hw_bitstream
add_custom_target(hw_bitstream
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/synth.sh ${CMAKE_CURRENT_BINARY_DIR}/bitstream ${HW_GENERATED}
  DEPENDS hw_generated USES_TERMINAL)
find_program(HW_YOSYS yosys)
find_program(HW_NEXTPNR nextpnr-ice40)
find_program(HW_ICEPACK icepack)
if(HW_YOSYS AND HW_NEXTPNR AND HW_ICEPACK)
  # The same flow as a test: it still synthesises, places, routes and meets 12 MHz.
  add_test(NAME hw_synthesis_meets_timing
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/synth.sh ${CMAKE_CURRENT_BINARY_DIR}/synthesis-test
            ${HW_GENERATED})
  set_tests_properties(hw_synthesis_meets_timing PROPERTIES LABELS "hw;synthesis" TIMEOUT 900
    PASS_REGULAR_EXPRESSION "achieved [0-9.]+ MHz, constraint 12.00 MHz: PASS")
endif()
