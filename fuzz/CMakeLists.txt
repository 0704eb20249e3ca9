# Fuzz targets (docs/fuzzing.md): each fuzz_<name>.cpp defines
# LLVMFuzzerTestOneInput for one reader or decoder, with a seed corpus in
# corpus/<name>/. In a clang build with CADMUS_FUZZ=ON (`make sanitize`) they
# link libFuzzer and ctest runs each for CADMUS_FUZZ_RUNS executions; in any
# other build they link replay_main.cpp and ctest runs each corpus file once.
option(CADMUS_FUZZ "Link the fuzz targets with libFuzzer (clang only)" OFF)
set(CADMUS_FUZZ_RUNS 20000 CACHE STRING "Executions of each fuzz target in its ctest run")
if(CADMUS_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "CADMUS_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()

set(cadmus_fuzz_targets protoc16 udp_frame log_reader http_request command_json plant_file
    scenario_file gcode fmi_model_description fmu_archive)
foreach(t ${cadmus_fuzz_targets})
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_link_libraries(fuzz_${t} PRIVATE cadmus_all cadmus_warnings)
  target_include_directories(fuzz_${t} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  if(CADMUS_FUZZ)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    add_test(NAME fuzz_${t}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:fuzz_${t}> ${corpus}
                     ${CMAKE_CURRENT_BINARY_DIR}/found/${t} ${CADMUS_FUZZ_RUNS})
    set_tests_properties(fuzz_${t} PROPERTIES LABELS "fuzz")
  else()
    target_sources(fuzz_${t} PRIVATE replay_main.cpp)
    add_test(NAME fuzz_corpus_${t} COMMAND fuzz_${t} ${corpus})
    set_tests_properties(fuzz_corpus_${t} PROPERTIES LABELS "unit")
  endif()
endforeach()
