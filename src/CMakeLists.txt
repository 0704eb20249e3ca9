# The library behind the command line: one folder per stage of the loop.
# Model-library sources (those parts that are not header-only) are globbed so
# that each model can be added as one file.
file(GLOB model_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/emulate/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/link/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/run/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/scenario/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/record/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/monitor/*.cpp)
# Shared, because compiled plants link against it too: a plant's equations may
# call the model library (discretisation, difference equations, file sources).
add_library(cadmus_core SHARED
  solve/transfer_function.cpp
  solve/discretise.cpp
  solve/difference_equation.cpp
  ${model_sources}
  common/find_program.cpp
  plant/plant.cpp
  plantdef/diagnostics.cpp
  plantdef/names.cpp
  plantdef/value_types.cpp
  plantdef/yaml_reader.cpp
  plantdef/parse_plant.cpp
  plantdef/validate_plant.cpp
  plantdef/generate_plant.cpp
  plantdef/compiler_output.cpp
  plantdef/build_plant.cpp
)
target_include_directories(cadmus_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(cadmus_core PRIVATE cadmus_warnings Eigen3::Eigen yaml-cpp fmt::fmt ${CMAKE_DL_LIBS})
# The recording's MAT export (libmatio) and its chunk checksums (zlib's crc32).
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET GLOBAL matio)
find_package(ZLIB REQUIRED)
target_link_libraries(cadmus_core PRIVATE PkgConfig::MATIO ZLIB::ZLIB)
# Generated plants are compiled against the public headers where they are.
target_compile_definitions(cadmus_core PRIVATE CADMUS_INCLUDE_DIR="${PROJECT_SOURCE_DIR}/include"
  CADMUS_LIBRARY_DIR="$<TARGET_FILE_DIR:cadmus_core>"
  CADMUS_FIRMWARE_BIN_DIR="${PROJECT_BINARY_DIR}/firmware")
target_include_directories(cadmus_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
