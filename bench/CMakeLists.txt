# Benchmarks. Header-only use of Cadmus's steppers, so no link to cadmus_core:
# the benchmark builds even while the library is being changed.
find_package(benchmark REQUIRED)
find_package(Boost REQUIRED CONFIG)  # Boost.Odeint, header-only, the RK4 to compare with

add_executable(cadmus_bench bench_steppers.cpp)
target_include_directories(cadmus_bench PRIVATE ${PROJECT_SOURCE_DIR}/include
                                               ${CMAKE_CURRENT_SOURCE_DIR})
# Imported targets' include directories are SYSTEM, so Boost's and the
# benchmark library's headers are exempt from -Werror on ours.
target_link_libraries(cadmus_bench PRIVATE benchmark::benchmark Boost::headers cadmus_warnings)

# `cmake --build build --target bench` (or `make -C build bench`): build, run
# the stepper comparison and print its summary.
add_custom_target(bench
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_steppers.sh $<TARGET_FILE:cadmus_bench>
          ${CMAKE_CURRENT_BINARY_DIR}/steppers.json
  DEPENDS cadmus_bench
  USES_TERMINAL
  COMMENT "Benchmarking the steppers on the CNC plant")
