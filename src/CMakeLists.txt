# The library behind the command line: one folder per stage of the loop.
add_library(cadmus_core
  solve/transfer_function.cpp
  solve/discretise.cpp
  solve/difference_equation.cpp
)
target_include_directories(cadmus_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(cadmus_core PRIVATE cadmus_warnings Eigen3::Eigen)
