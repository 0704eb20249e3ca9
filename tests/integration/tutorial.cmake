# docs/tutorial.md run word for word: its files written, its commands typed in one
# shell under a fresh HOME, their output compared with the page's.
add_test(NAME tutorial
  COMMAND ${CADMUS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/integration/tutorial.py
          ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tutorial
          ${CMAKE_C_COMPILER} "${CMAKE_C_FLAGS}")
set_tests_properties(tutorial PROPERTIES LABELS integration)
