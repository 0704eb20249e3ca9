add_executable(cadmus main.cpp demo_spindle.cpp generate_cutting_forces.cpp
  plant_commands.cpp
  scenario_command.cpp
  export_command.cpp
  export_fmu_command.cpp
  grade_command.cpp
  campaign_command.cpp
  view_command.cpp
  stop_signal.cpp
  run_summary.cpp
  progress_line.cpp)
# The command line compiles against the public headers only (the session and campaign layers').
target_link_libraries(cadmus PRIVATE cadmus_campaign cadmus_session cadmus_warnings fmt::fmt CLI11::CLI11)
# `cadmus --version` prints the project version.
target_compile_definitions(cadmus PRIVATE CADMUS_VERSION="${PROJECT_VERSION}")
# `cadmus view` serves the UI the web build wrote (as a run's monitor does).
target_compile_definitions(cadmus PRIVATE CADMUS_WEB_ROOT="${PROJECT_BINARY_DIR}/web/dist")
