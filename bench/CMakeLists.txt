# Benchmarks: the steppers (header-only) against Boost.Odeint, and a plant
# generated from YAML (through cadmus_core) against the hand-written one.
find_package(benchmark REQUIRED)
find_package(Boost REQUIRED CONFIG)  # Boost.Odeint, header-only, the RK4 to compare with

add_executable(cadmus_bench bench_steppers.cpp bench_generated_plant.cpp)
target_include_directories(cadmus_bench PRIVATE ${PROJECT_SOURCE_DIR}/include
                                               ${CMAKE_CURRENT_SOURCE_DIR})
# Imported targets' include directories are SYSTEM, so Boost's and the
# benchmark library's headers are exempt from -Werror on ours.
target_link_libraries(cadmus_bench PRIVATE benchmark::benchmark Boost::headers cadmus_warnings
  cadmus_core)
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
