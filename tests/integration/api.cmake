# The run API's documented example (docs/api.md), compiled from the doc's own
# text and run: if the doc and the API drift apart, this fails.
set(API_DOC ${PROJECT_SOURCE_DIR}/docs/api.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${API_DOC})
file(READ ${API_DOC} api_doc)
string(REGEX MATCH "```cpp\n(.*int main[^`]*)```" api_block "${api_doc}")
if(NOT CMAKE_MATCH_1)
  message(FATAL_ERROR "docs/api.md: no ```cpp block with a main() found")
endif()
# Rewritten only when the doc's text changes, so a configure does not rebuild it.
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/api_example.cpp CONTENT "${CMAKE_MATCH_1}" @ONLY)
add_executable(api_example ${CMAKE_CURRENT_BINARY_DIR}/api_example.cpp)
target_link_libraries(api_example PRIVATE cadmus_session)
add_test(NAME api_doc_example
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/api/run_example.sh $<TARGET_FILE:api_example>
          ${PROJECT_SOURCE_DIR}/scenarios/spindle)
set_tests_properties(api_doc_example PROPERTIES LABELS integration
  ENVIRONMENT CADMUS_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/plant-cache)

# The API's own tests: stepping, conditions, sets, errors as data.
cadmus_test(test_session integration api/test_session.cpp)
target_compile_definitions(test_session PRIVATE
  CADMUS_TEST_CACHE="${CMAKE_CURRENT_BINARY_DIR}/plant-cache")

# The layers hold: a lower layer's source cannot include an upper layer's header.
add_test(NAME layers_reverse_include
  COMMAND ${CADMUS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/layers/reverse_include.py
          ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(layers_reverse_include PROPERTIES LABELS unit)

# The monitor's changes (offset, scale, sensor fault) through the API.
cadmus_test(test_session_commands integration api/test_session_commands.cpp)
target_compile_definitions(test_session_commands PRIVATE
  CADMUS_TEST_CACHE="${CMAKE_CURRENT_BINARY_DIR}/plant-cache")
add_dependencies(test_session_commands cadmus_reference_controller)

# The controller and the clocks: the first commands start the clock, an exit ends the run.
cadmus_test(test_session_controller integration api/test_session_controller.cpp)
target_compile_definitions(test_session_controller PRIVATE
  CADMUS_TEST_CACHE="${CMAKE_CURRENT_BINARY_DIR}/plant-cache")
add_dependencies(test_session_controller cadmus_reference_controller)
