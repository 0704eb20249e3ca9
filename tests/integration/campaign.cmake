# Campaigns (docs/campaigns.md): the file format and its refusals, the local
# backend's table, resuming, interruption, timeouts and failures, and the
# Slurm backend on a real single-node cluster started for the test.
cadmus_test(test_campaign_file unit campaign/test_campaign_file.cpp)
target_compile_definitions(test_campaign_file PRIVATE
  CADMUS_TEST_CACHE="${CMAKE_CURRENT_BINARY_DIR}/campaign-cache")

add_test(NAME campaign_local
  COMMAND ${CADMUS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/campaign/campaign_local.py
          $<TARGET_FILE:cadmus> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/campaign-local)
set_tests_properties(campaign_local PROPERTIES LABELS integration TIMEOUT 600
  ENVIRONMENT "CADMUS_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/campaign-cache")

# Skipped (status 77) only when a daemon cannot start; the reason is printed.
add_test(NAME campaign_slurm
  COMMAND ${CADMUS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/campaign/campaign_slurm.py
          $<TARGET_FILE:cadmus> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/campaign-slurm)
set_tests_properties(campaign_slurm PROPERTIES LABELS integration TIMEOUT 900 SKIP_RETURN_CODE 77
  RUN_SERIAL TRUE
  ENVIRONMENT "CADMUS_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/campaign-cache")
