# The Python module's tests and the examples (docs/python.md), run by Debian's
# python3-pytest on the module in the build tree, over the real links, one ctest
# per file. Each gets its own plant cache and pytest temporary folder in the build.
if(TARGET cadmus_python)
  # pytest makes each --basetemp itself, but not the folder that holds them.
  file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/tests/python)
  set(python_env
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
    "CADMUS_CACHE_DIR=${PROJECT_BINARY_DIR}/tests/python/plant-cache"
    "CADMUS_EXE=$<TARGET_FILE:cadmus>"
    "PATH=${PROJECT_BINARY_DIR}/firmware:$ENV{PATH}")
  file(GLOB python_test_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/python/test_*.py
    ${PROJECT_SOURCE_DIR}/examples/python/test_*.py)
  foreach(file ${python_test_files})
    get_filename_component(name ${file} NAME_WE)
    get_filename_component(folder ${file} DIRECTORY)
    get_filename_component(area ${folder} DIRECTORY)
    get_filename_component(area ${area} NAME)  # tests or examples
    set(test python_${area}_${name})
    add_test(NAME ${test}
      COMMAND ${CADMUS_PYTHON} -m pytest -q -p no:cacheprovider --basetemp=${PROJECT_BINARY_DIR}/tests/python/${test}
              ${file}
      WORKING_DIRECTORY ${folder})
    set_tests_properties(${test} PROPERTIES ENVIRONMENT "${python_env}" LABELS "integration;python" TIMEOUT 600)
    if(area STREQUAL "examples")
      # Long lockstep runs over ptys: two of them at once on a loaded machine have
      # been seen to stall the CNC and antenna loops (the command line's runs too).
      set_tests_properties(${test} PROPERTIES RUN_SERIAL TRUE)
    endif()
  endforeach()
endif()

# `cmake --install` puts the package on the system python3's path, and it works from there.
if(TARGET cadmus_python)
  add_test(NAME python_installed_module
    COMMAND ${CADMUS_PYTHON} ${PROJECT_SOURCE_DIR}/tests/python/check_install.py ${PROJECT_BINARY_DIR}
            ${PROJECT_BINARY_DIR}/tests/python/install-stage ${PROJECT_SOURCE_DIR}/scenarios/spindle)
  set_tests_properties(python_installed_module PROPERTIES LABELS "integration;python"
    ENVIRONMENT "CADMUS_CACHE_DIR=${PROJECT_BINARY_DIR}/tests/python/plant-cache")
endif()
