# The library behind the command line: one folder per stage of the loop.
# Model-library sources (those parts that are not header-only) are globbed so
# that each model can be added as one file.
file(GLOB model_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp)
add_library(cadmus_core
  solve/transfer_function.cpp
  solve/discretise.cpp
  solve/difference_equation.cpp
  ${model_sources}
)
target_include_directories(cadmus_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(cadmus_core PRIVATE cadmus_warnings Eigen3::Eigen)
