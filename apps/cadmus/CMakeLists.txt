add_executable(cadmus main.cpp demo_spindle.cpp generate_cutting_forces.cpp
  plant_commands.cpp
  scenario_command.cpp
  modbus_settings.cpp
  export_command.cpp
  grade_command.cpp)
target_link_libraries(cadmus PRIVATE cadmus_core cadmus_warnings fmt::fmt CLI11::CLI11)
# The plant commands use the library's internal plant-definition headers.
target_include_directories(cadmus PRIVATE ${PROJECT_SOURCE_DIR}/src)
# The monitor serves the UI that web/ builds into the build tree.
target_compile_definitions(cadmus PRIVATE CADMUS_WEB_ROOT="${PROJECT_BINARY_DIR}/web/dist")
