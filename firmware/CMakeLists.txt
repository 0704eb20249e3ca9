# The controller-side C99 library (no allocation, no stdio), its Linux HAL, the
# reference controller program and their tests (docs/firmware.md).

# Portable: what a board compiles. Protocol code must not need floating point; where
# the compiler can prove it (x86 GCC's -mgeneral-regs-only rejects any FP use), it does.
set(cadmus_fw_protocol_sources src/common.c src/protoc16.c src/udp_frame.c
  src/udp_client.c src/ctl_run.c src/text.c)
add_library(cadmus_fw STATIC ${cadmus_fw_protocol_sources} src/encoding.c src/pid.c
  src/controller.c src/ctl_file.c)
target_include_directories(cadmus_fw PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cadmus_fw PRIVATE cadmus_warnings)
set_target_properties(cadmus_fw PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
  C_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
include(CheckCCompilerFlag)
check_c_compiler_flag(-mgeneral-regs-only CADMUS_FW_HAS_GENERAL_REGS_ONLY)
if(CADMUS_FW_HAS_GENERAL_REGS_ONLY)
  set_source_files_properties(${cadmus_fw_protocol_sources} PROPERTIES
    COMPILE_OPTIONS -mgeneral-regs-only)
endif()

# PC only: termios serial and UDP sockets for the reference controller and the tests.
add_library(cadmus_fw_linux STATIC linux/src/linux_serial.c linux/src/linux_udp.c)
target_include_directories(cadmus_fw_linux PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/linux/include)
target_link_libraries(cadmus_fw_linux PUBLIC cadmus_fw PRIVATE cadmus_warnings)
set_target_properties(cadmus_fw_linux PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
  C_EXTENSIONS OFF)

add_executable(cadmus_reference_controller examples/reference_controller.c)
target_link_libraries(cadmus_reference_controller PRIVATE cadmus_fw_linux cadmus_warnings)
set_target_properties(cadmus_reference_controller PROPERTIES C_STANDARD 99
  C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)

# The spindle scenario's example controllers (scenarios/spindle/README.md): small
# programs on the library, as a student would write them.
foreach(law sliding_mode hysteresis fuzzy)
  add_executable(cadmus_spindle_${law} examples/spindle_${law}.c examples/spindle_loop.c)
  target_link_libraries(cadmus_spindle_${law} PRIVATE cadmus_fw_linux cadmus_warnings)
  set_target_properties(cadmus_spindle_${law} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
    C_EXTENSIONS OFF)
endforeach()

# The antenna's reference controller: a course project's loop over Protoc16.
add_executable(cadmus_antenna_controller examples/antenna_controller.c)
target_link_libraries(cadmus_antenna_controller PRIVATE cadmus_fw_linux cadmus_warnings m)
set_target_properties(cadmus_antenna_controller PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
  C_EXTENSIONS OFF)

# The 3-axis CNC scenario's controller (scenarios/cnc): PID with feed-forward per axis.
add_executable(cadmus_cnc_axis_controller examples/cnc_axis_controller.c)
target_link_libraries(cadmus_cnc_axis_controller PRIVATE cadmus_fw_linux cadmus_warnings m)
set_target_properties(cadmus_cnc_axis_controller PROPERTIES C_STANDARD 99
  C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)

# A PLC-shaped Modbus master on libmodbus (docs/wiring.md "A PLC over Modbus").
find_package(PkgConfig REQUIRED)
pkg_check_modules(FW_MODBUS REQUIRED IMPORTED_TARGET libmodbus)
add_executable(cadmus_modbus_plc_master examples/modbus_plc_master.c)
target_link_libraries(cadmus_modbus_plc_master PRIVATE cadmus_fw PkgConfig::FW_MODBUS cadmus_warnings)
set_target_properties(cadmus_modbus_plc_master PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
  C_EXTENSIONS OFF)

# Tests. The top level includes CTest after this directory, so testing is enabled here
# too; BUILD_TESTING=OFF (from the cache or the command line) turns them off.
if(NOT DEFINED BUILD_TESTING OR BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(Threads REQUIRED)
  include(GoogleTest)
  file(GLOB cadmus_fw_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/unit/firmware/test_*.cpp)
  foreach(source ${cadmus_fw_tests})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE cadmus_fw_linux cadmus_warnings GTest::gtest_main
      Threads::Threads)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/firmware)
    target_compile_definitions(${name} PRIVATE
      CADMUS_REFERENCE_CONTROLLER="$<TARGET_FILE:cadmus_reference_controller>"
      CADMUS_FIRMWARE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    add_dependencies(${name} cadmus_reference_controller)
    # The program-against-simulator runs are integration tests; the rest are unit tests.
    set(label unit)
    if(name STREQUAL "test_fw_reference_controller")
      set(label integration)
    endif()
    gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 30)
  endforeach()

  # The portable library must not call the allocator or stdio: its objects' undefined
  # symbols are checked against what a bare C library provides.
  add_test(NAME firmware_library_symbols
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DLIBRARY=$<TARGET_FILE:cadmus_fw>
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake)
  set_tests_properties(firmware_library_symbols PROPERTIES LABELS unit)
endif()
