# Modbus TCP and RTU (docs/protocols.md "Modbus"): pymodbus and mbpoll masters close the
# spindle loop through `cadmus run`, judged against the in-process loop; malformed frames.
cadmus_test(test_modbus_runs integration integration/test_modbus_runs.cpp)
target_include_directories(test_modbus_runs PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_modbus_runs PRIVATE cadmus_fw)
target_compile_definitions(test_modbus_runs PRIVATE CADMUS_EXE="$<TARGET_FILE:cadmus>")
add_dependencies(test_modbus_runs cadmus cadmus_modbus_plc_master)
# The link tests talk to the links through libmodbus's own client.
target_link_libraries(test_modbus_link PRIVATE PkgConfig::MODBUS)
