# The Python module `cadmus` (docs/python.md): pybind11 bindings of the run API
# (cadmus::Session, the RunReport, the binary log) for Debian's python3, laid out
# in the build tree as a package (build/python/cadmus/), so that
# PYTHONPATH=build/python is all it takes to import it; `cmake --install`
# puts the package where the system python3 looks.
set(Python3_EXECUTABLE ${CADMUS_PYTHON})  # Debian's, as the tests use
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
# Debian's python3-pybind11 keeps its CMake files in the package.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pybind11; print(pybind11.get_cmake_dir())"
  OUTPUT_VARIABLE pybind11_cmake_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
find_package(pybind11 2.10 REQUIRED CONFIG HINTS ${pybind11_cmake_dir})

set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/cadmus)
file(GLOB binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(cadmus_python MODULE ${binding_sources})
set_target_properties(cadmus_python PROPERTIES OUTPUT_NAME _cadmus
  LIBRARY_OUTPUT_DIRECTORY ${package_dir}
  # Installed beside the core library it needs (see below).
  INSTALL_RPATH "$ORIGIN")
target_link_libraries(cadmus_python PRIVATE cadmus_session cadmus_warnings Python3::NumPy)
# The controller programs the examples and tests start are found in the build.
add_dependencies(cadmus_python cadmus_reference_controller cadmus_antenna_controller cadmus_cnc_axis_controller)

# The pure-Python part of the package, copied when it changes.
file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cadmus/*.py)
set(package_copies "")
foreach(source ${package_sources})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${package_dir}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${package_dir}/${name}
    DEPENDS ${source})
  list(APPEND package_copies ${package_dir}/${name})
endforeach()
add_custom_target(cadmus_python_package ALL DEPENDS ${package_copies})
add_dependencies(cadmus_python cadmus_python_package)

# Where the system python3 finds packages: Debian's /usr/lib/python3/dist-packages
# under /usr, /usr/local/lib/python3.X/dist-packages under any other prefix.
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(python_install_default lib/python3/dist-packages)
else()
  set(python_install_default lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
endif()
set(CADMUS_PYTHON_INSTALL_DIR ${python_install_default} CACHE STRING
  "Where `cmake --install` puts the cadmus package, relative to the prefix")
install(TARGETS cadmus_python LIBRARY DESTINATION ${CADMUS_PYTHON_INSTALL_DIR}/cadmus COMPONENT python)
install(TARGETS cadmus_core LIBRARY DESTINATION ${CADMUS_PYTHON_INSTALL_DIR}/cadmus COMPONENT python)
install(FILES ${package_sources} DESTINATION ${CADMUS_PYTHON_INSTALL_DIR}/cadmus COMPONENT python)
