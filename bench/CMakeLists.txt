# Benchmarks: the steppers (header-only) against Boost.Odeint, and a plant
# generated from YAML (through the plant-definition layer) against the hand-written one.
find_package(benchmark REQUIRED)
find_package(Boost REQUIRED CONFIG)  # Boost.Odeint, header-only, the RK4 to compare with

add_executable(cadmus_bench bench_steppers.cpp bench_generated_plant.cpp)
target_include_directories(cadmus_bench PRIVATE ${PROJECT_SOURCE_DIR}/include
                                               ${CMAKE_CURRENT_SOURCE_DIR})
# Imported targets' include directories are SYSTEM, so Boost's and the
# benchmark library's headers are exempt from -Werror on ours.
target_link_libraries(cadmus_bench PRIVATE benchmark::benchmark Boost::headers cadmus_warnings
  cadmus_all)
target_include_directories(cadmus_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(cadmus_bench PRIVATE CADMUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CADMUS_BINARY_DIR="${PROJECT_BINARY_DIR}")

# `cmake --build build --target bench` (or `make -C build bench`): build, run
# the stepper comparison and print its summary.
add_custom_target(bench
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_steppers.sh $<TARGET_FILE:cadmus_bench>
          ${CMAKE_CURRENT_BINARY_DIR}/steppers.json
  DEPENDS cadmus_bench
  USES_TERMINAL
  COMMENT "Benchmarking the steppers on the CNC plant")

# Lockstep steps per second against a raw ping-pong of the same bytes (bench/run_links.sh):
# the real executive, links and spindle plant (the session library), a controller thread on the
# firmware library and its Linux HAL (cadmus_fw_linux). A plain timed loop, no framework.
find_package(Threads REQUIRED)
# The executive's own step on a plant that computes nothing, beside that plant's step alone.
add_executable(cadmus_bench_executive bench_executive.cpp)
target_include_directories(cadmus_bench_executive PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cadmus_bench_executive PRIVATE benchmark::benchmark cadmus_all cadmus_warnings)
target_compile_definitions(cadmus_bench_executive PRIVATE CADMUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CADMUS_BINARY_DIR="${PROJECT_BINARY_DIR}")

add_executable(cadmus_bench_links bench_links.cpp link_lockstep.cpp link_raw_pingpong.cpp)
target_include_directories(cadmus_bench_links PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cadmus_bench_links PRIVATE cadmus_all cadmus_fw_linux Threads::Threads cadmus_warnings)
target_compile_definitions(cadmus_bench_links PRIVATE CADMUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CADMUS_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_custom_target(bench_links
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_links.sh $<TARGET_FILE:cadmus_bench_links>
          ${CMAKE_CURRENT_BINARY_DIR}/links.json
  DEPENDS cadmus_bench_links
  USES_TERMINAL
  COMMENT "Benchmarking lockstep steps per second over UDP and a pty")

# Lockstep cycles per second over Modbus TCP and RTU on a pty against a raw libmodbus
# master/slave ping-pong of the same requests (bench/run_modbus.sh; BENCHMARKS.md "Modbus").
add_executable(cadmus_bench_modbus bench_modbus.cpp modbus_lockstep.cpp modbus_raw_pingpong.cpp)
target_include_directories(cadmus_bench_modbus PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cadmus_bench_modbus PRIVATE cadmus_all cadmus_fw PkgConfig::MODBUS Threads::Threads
  cadmus_warnings)
target_compile_definitions(cadmus_bench_modbus PRIVATE CADMUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CADMUS_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_custom_target(bench_modbus
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_modbus.sh $<TARGET_FILE:cadmus_bench_modbus>
          ${CMAKE_CURRENT_BINARY_DIR}/modbus.json
  DEPENDS cadmus_bench_modbus
  USES_TERMINAL
  COMMENT "Benchmarking lockstep cycles per second over Modbus TCP and RTU")

# Wake-up latency of a real-time run of the CNC plant against cyclictest (bench/run_realtime.sh;
# needs root for SCHED_FIFO and Debian's rt-tests). About 4.5 minutes.
add_custom_target(bench_realtime
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_realtime.sh $<TARGET_FILE:cadmus>
          ${CMAKE_CURRENT_BINARY_DIR}/realtime
  DEPENDS cadmus
  USES_TERMINAL
  COMMENT "Benchmarking real-time wake-up latency against cyclictest")

# The recording at 32 channels x 10 kHz: the binary log alone against the log and the live
# CSV under the same load (bench/run_recorder.sh DURATION_S; BENCHMARKS.md "Recorder"). A plain timed run.
add_executable(cadmus_bench_recorder bench_recorder.cpp)
target_include_directories(cadmus_bench_recorder PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cadmus_bench_recorder PRIVATE cadmus_all Threads::Threads cadmus_warnings)
add_custom_target(bench_recorder
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_recorder.sh 600 $<TARGET_FILE:cadmus_bench_recorder>
          ${CMAKE_CURRENT_BINARY_DIR}/recorder
  DEPENDS cadmus_bench_recorder
  USES_TERMINAL
  COMMENT "Benchmarking the recorder: 32 channels at 10 kHz for 10 minutes, then the log and CSV peer")

# Steps per second of the spindle plant stepped from Python (one step a call, and
# 1000) against the same through the C++ API, in one run (bench/python_steps.py;
# BENCHMARKS.md "Python").
add_executable(cadmus_bench_session_steps session_steps.cpp)
target_link_libraries(cadmus_bench_session_steps PRIVATE cadmus_session cadmus_warnings)
if(TARGET cadmus_python)
  add_custom_target(bench_python
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python
            ${CADMUS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python_steps.py
            $<TARGET_FILE:cadmus_bench_session_steps> ${PROJECT_SOURCE_DIR}/scenarios/spindle
            ${CMAKE_CURRENT_BINARY_DIR}/python_steps.json
    DEPENDS cadmus_bench_session_steps cadmus_python
    USES_TERMINAL
    COMMENT "Benchmarking steps per second from Python against the C++ API")
endif()
# Campaign throughput and per-run overhead: cadmus run one after another against the
# local backend and the Slurm backend on a one-node cluster started for the purpose
# (bench/run_campaign.py RUNS; BENCHMARKS.md "Campaigns"). A few minutes.
add_custom_target(bench_campaign
  COMMAND ${CADMUS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_campaign.py 200 $<TARGET_FILE:cadmus>
          ${CMAKE_CURRENT_BINARY_DIR}/campaign
  DEPENDS cadmus
  USES_TERMINAL
  COMMENT "Benchmarking campaign throughput, local and Slurm, against cadmus run")
# An imported Model Exchange FMU against the same plant generated natively, and a
# Co-Simulation FMU's step against its bare doStep loop (bench/run_fmi.sh; BENCHMARKS.md "FMI").
add_executable(cadmus_bench_fmi bench_fmi.cpp)
target_include_directories(cadmus_bench_fmi PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cadmus_bench_fmi PRIVATE benchmark::benchmark cadmus_all cadmus_warnings ${CMAKE_DL_LIBS})
target_compile_definitions(cadmus_bench_fmi PRIVATE CADMUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CADMUS_BINARY_DIR="${PROJECT_BINARY_DIR}")
if(TARGET test_fmus)
  add_dependencies(cadmus_bench_fmi test_fmus)
endif()
add_custom_target(bench_fmi
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fmi.sh $<TARGET_FILE:cadmus_bench_fmi>
          ${CMAKE_CURRENT_BINARY_DIR}/fmi.json
  DEPENDS cadmus_bench_fmi
  USES_TERMINAL
  COMMENT "Benchmarking an imported FMU's step against the native plant")

# The spindle's two PWM registers on the C++ emulators and on the Verilated FPGA cores
# (hw/README.md "In a scenario"), where the build has them:
#   build/bench/cadmus_bench_verilated
if(TARGET cadmus_verilated_models)
  add_executable(cadmus_bench_verilated bench_verilated_lines.cpp)
  target_link_libraries(cadmus_bench_verilated PRIVATE benchmark::benchmark cadmus_all cadmus_warnings)
endif()
