# The recording (docs/recording.md): the binary log's exports checked by
# independent readers (Python's csv module, numpy, scipy.io.loadmat, Octave).

# record_tool writes a log of known values through LogRecorder, and runs the
# `export` subcommand exactly as `cadmus export` does (export_command.cpp).
set(record_out ${PROJECT_BINARY_DIR}/tests/record)
add_executable(record_tool integration/record_tool.cpp
  ${PROJECT_SOURCE_DIR}/apps/cadmus/export_command.cpp)
target_include_directories(record_tool PRIVATE ${PROJECT_SOURCE_DIR}/apps/cadmus)
target_link_libraries(record_tool PRIVATE cadmus_all cadmus_warnings fmt::fmt CLI11::CLI11)

add_test(NAME record_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${record_out})
set_tests_properties(record_clean PROPERTIES FIXTURES_SETUP record_clean LABELS integration)
add_test(NAME record_write_known COMMAND record_tool write ${record_out}/known.log)
set_tests_properties(record_write_known PROPERTIES
  FIXTURES_REQUIRED record_clean FIXTURES_SETUP record_known LABELS integration)

# record_export(NAME CHECKER CHECKER_ARGS... -- EXPORT_ARGS...): one export of
# the known log, then the independent reader that checks it.
function(record_export name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "CHECK;EXPORT")
  add_test(NAME record_export_${name}
    COMMAND record_tool export ${record_out}/known.log ${arg_EXPORT})
  set_tests_properties(record_export_${name} PROPERTIES
    FIXTURES_REQUIRED record_known FIXTURES_SETUP record_${name} LABELS integration)
  add_test(NAME record_check_${name} COMMAND ${arg_CHECK})
  set_tests_properties(record_check_${name} PROPERTIES
    FIXTURES_REQUIRED record_${name} LABELS integration)
endfunction()

set(ref ${CMAKE_CURRENT_SOURCE_DIR}/reference)
record_export(csv_plain
  EXPORT --format csv --out ${record_out}/plain.csv
  CHECK ${CADMUS_PYTHON} ${ref}/record_check_csv.py ${record_out}/plain.csv , . 1 all)
record_export(csv_decimal_comma
  EXPORT --format csv --out ${record_out}/comma.csv --delimiter semicolon --decimal , --every 3
  CHECK ${CADMUS_PYTHON} ${ref}/record_check_csv.py ${record_out}/comma.csv semicolon , 3 all)
record_export(csv_tab_chosen
  EXPORT --format csv --out ${record_out}/tab.csv --delimiter tab --decimal ,
         --variables "bits,taps,2nd-order" --every 7
  CHECK ${CADMUS_PYTHON} ${ref}/record_check_csv.py ${record_out}/tab.csv tab , 7 "bits,taps,2nd-order")
record_export(dat
  EXPORT --format dat --out ${record_out}/known --every 3
  CHECK ${CADMUS_PYTHON} ${ref}/record_check_dat.py ${record_out}/known 3)
record_export(mat_scipy
  EXPORT --format mat --out ${record_out}/known_v5.mat --every 4
  CHECK ${CADMUS_PYTHON} ${ref}/record_check_mat.py ${record_out}/known_v5.mat 4)

# Octave reads both MAT versions the export writes (scipy reads only v5).
find_program(CADMUS_OCTAVE octave-cli)
if(CADMUS_OCTAVE)
  foreach(version 5 7.3)
    string(REPLACE "." "" tag ${version})
    record_export(mat_octave_v${tag}
      EXPORT --format mat --mat-version ${version} --out ${record_out}/octave_v${tag}.mat --every 5
      CHECK ${CADMUS_OCTAVE} --norc --no-gui --quiet
            ${CMAKE_CURRENT_SOURCE_DIR}/reference/record_check_mat.m
            ${record_out}/octave_v${tag}.mat 5 ${version})
  endforeach()
endif()

# Bad export options are refused naming the option (exit status 1, message).
foreach(check exit message)
  add_test(NAME record_export_refuses_same_separators_${check}
    COMMAND record_tool export ${record_out}/known.log --format csv --out ${record_out}/x.csv
            --decimal ,)
endforeach()
set_tests_properties(record_export_refuses_same_separators_exit PROPERTIES
  FIXTURES_REQUIRED record_known WILL_FAIL TRUE LABELS integration)
set_tests_properties(record_export_refuses_same_separators_message PROPERTIES
  FIXTURES_REQUIRED record_known LABELS integration
  PASS_REGULAR_EXPRESSION "CSV delimiter ',' is also the decimal separator")

# The same export through the real command line, once main.cpp has the subcommand
# (configuration is redone when main.cpp changes, so the test appears with it).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/apps/cadmus/main.cpp)
file(READ ${PROJECT_SOURCE_DIR}/apps/cadmus/main.cpp cadmus_main_source)
if(cadmus_main_source MATCHES "add_export_subcommand")
  add_test(NAME record_export_cli_csv
    COMMAND $<TARGET_FILE:cadmus> export ${record_out}/known.log --format csv
            --out ${record_out}/cli.csv --delimiter semicolon --decimal ,)
  set_tests_properties(record_export_cli_csv PROPERTIES
    FIXTURES_REQUIRED record_known FIXTURES_SETUP record_cli_csv LABELS integration)
  add_test(NAME record_check_cli_csv
    COMMAND ${CADMUS_PYTHON} ${ref}/record_check_csv.py ${record_out}/cli.csv semicolon , 1 all)
  set_tests_properties(record_check_cli_csv PROPERTIES
    FIXTURES_REQUIRED record_cli_csv LABELS integration)
endif()

# The format document is enough to read a log: a reader written from it alone.
add_test(NAME record_check_format_python
  COMMAND ${CADMUS_PYTHON} ${ref}/record_read_log.py ${record_out}/known.log --check-known)
set_tests_properties(record_check_format_python PROPERTIES
  FIXTURES_REQUIRED record_known LABELS integration)

# The same reader resynchronises after damage as the C++ reader does.
add_test(NAME record_check_format_python_damaged
  COMMAND ${CADMUS_PYTHON} ${ref}/record_read_damaged.py ${record_out}/known.log
          ${record_out}/damaged-python $<TARGET_FILE:cadmus>)
set_tests_properties(record_check_format_python_damaged PROPERTIES
  FIXTURES_REQUIRED record_known LABELS integration)

# A damaged chunk inside the log: skipped, named, the end marker found, exit 5.
add_test(NAME record_damaged_export
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/record_damaged_export.sh $<TARGET_FILE:cadmus>
          ${record_out}/known.log ${record_out}/damaged)
set_tests_properties(record_damaged_export PROPERTIES FIXTURES_REQUIRED record_known LABELS integration)
