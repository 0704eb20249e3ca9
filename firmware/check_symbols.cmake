# Fails when the portable firmware library needs anything but the freestanding-friendly
# parts of the C library (memory and string helpers, strtod): no malloc, no stdio.
# Run as: cmake -DNM=<nm> -DLIBRARY=<libcadmus_fw.a> -P check_symbols.cmake
cmake_policy(VERSION 3.25)
execute_process(COMMAND ${NM} --undefined-only --format=posix ${LIBRARY}
  OUTPUT_VARIABLE listing RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NM} failed on ${LIBRARY}")
endif()
set(allowed memcpy memset memcmp strcmp strncmp strlen strtod)
string(REPLACE "\n" ";" lines "${listing}")
set(external "")
foreach(line ${lines})
  if(line MATCHES "^([A-Za-z_][A-Za-z0-9_.@]*) U")
    set(symbol ${CMAKE_MATCH_1})
    # A sanitizer build instruments the library: calls into the sanitizer's
    # runtime are the build's, not the firmware's.
    if(NOT symbol MATCHES "^cadmus_" AND NOT symbol MATCHES "^__(asan|ubsan|tsan|msan|lsan|sanitizer|sancov)_")
      list(APPEND external ${symbol})
    endif()
  endif()
endforeach()
list(REMOVE_DUPLICATES external)
set(bad "")
foreach(symbol ${external})
  if(NOT symbol IN_LIST allowed)
    list(APPEND bad ${symbol})
  endif()
endforeach()
if(bad)
  message(FATAL_ERROR "the firmware library uses ${bad}; allowed outside itself: ${allowed}")
endif()
message(STATUS "firmware library calls outside itself: ${external}")
