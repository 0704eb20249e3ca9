# The Verilator models behind the verilated layer, in a library of their own because
# Verilator's generated C++ is not held to the project's warnings (SYSTEM: its headers
# are not either, where the layer includes them). Arguments as hw/CMakeLists.txt's.
set(rtl ${PROJECT_SOURCE_DIR}/hw/rtl)
set(args -Wall -Wno-WIDTH -Wno-UNUSEDSIGNAL -Wno-UNUSEDPARAM -I${rtl} -O3)
add_library(cadmus_verilated_models STATIC)
set_target_properties(cadmus_verilated_models PROPERTIES POSITION_INDEPENDENT_CODE ON SYSTEM ON)

# The encoder spreads a period's edges over kMaxCommandEdges ticks at spacing 1, as
# emulate::EncoderDifference's C++ emulator does (the adapter checks the number), so
# both carry the same edges; COUNTS_PER_REV only places the index, which no register
# carries; 48 bits of position from the run's first count.
set(CADMUS_CORE_ENCODER_TICKS 32767)
set(CADMUS_CORE_ENCODER_POS_WIDTH 48)
verilate(cadmus_verilated_models SOURCES ${rtl}/encoder_emulator.v TOP_MODULE encoder_emulator
  PREFIX Vcore_encoder VERILATOR_ARGS ${args} -GTICKS_PER_PERIOD=${CADMUS_CORE_ENCODER_TICKS}
  -GMIN_SPACING=1 -GCOUNTS_PER_REV=4096 -GPOS_WIDTH=${CADMUS_CORE_ENCODER_POS_WIDTH})

# The receiver's period is a parameter of the logic: one receiver and one divider per
# period, and a table of them for the layer.
set(includes "")
set(entries "")
list(LENGTH CADMUS_HW_PWM_PERIODS count)
foreach(p ${CADMUS_HW_PWM_PERIODS})
  # The divider answers 33 ticks after a window ends; a shorter period restarts it first.
  if(NOT p MATCHES "^[0-9]+$" OR p LESS 34 OR p GREATER 1048576)
    message(FATAL_ERROR "CADMUS_HW_PWM_PERIODS: '${p}' is not a period of 34..2^20 clock ticks "
      "(the receiver's duty divider takes 33 ticks, rtl/duty_divider.v)")
  endif()
  verilate(cadmus_verilated_models SOURCES ${rtl}/pwm_receiver.v ${rtl}/duty_divider.v
    TOP_MODULE pwm_receiver PREFIX Vcore_pwm_receiver_${p} VERILATOR_ARGS ${args} -GPERIOD_TICKS=${p})
  verilate(cadmus_verilated_models SOURCES ${rtl}/duty_divider.v TOP_MODULE duty_divider
    PREFIX Vcore_duty_divider_${p} VERILATOR_ARGS ${args} -GPERIOD_TICKS=${p} -GHIGH_WIDTH=21)
  string(APPEND includes "#include \"Vcore_pwm_receiver_${p}.h\"\n#include \"Vcore_duty_divider_${p}.h\"\n")
  string(APPEND entries "    {${p}, &make<Vcore_pwm_receiver_${p}, Vcore_duty_divider_${p}>},\n")
endforeach()
set(CADMUS_PWM_MODEL_INCLUDES "${includes}")
set(CADMUS_PWM_MODEL_ENTRIES "${entries}")
set(CADMUS_PWM_MODEL_COUNT ${count})
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/verilated/pwm_models.cpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/verilated/pwm_models.cpp @ONLY)
message(STATUS "verilated: encoder core, pwm_receiver cores for ${CADMUS_HW_PWM_PERIODS} ticks")
