add_executable(cadmus main.cpp demo_spindle.cpp)
target_link_libraries(cadmus PRIVATE cadmus_core cadmus_warnings fmt::fmt CLI11::CLI11)
