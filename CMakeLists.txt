cmake_minimum_required(VERSION 3.25)
project(cadmus VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Warnings are errors on the project's own code only; third-party headers
# come in as SYSTEM includes and never break the build.
add_library(cadmus_warnings INTERFACE)
target_compile_options(cadmus_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)
# GCC 12 at -O3 reports -Wrestrict inside libstdc++ on ordinary std::string
# concatenation (GCC bug 105329): a false positive that is not ours to fix.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(cadmus_warnings INTERFACE -Wno-restrict)
endif()

# The independent reference scripts need Debian's python3 with scipy, not
# whatever python3 happens to be first on PATH.
set(CADMUS_PYTHON /usr/bin/python3 CACHE FILEPATH "python3 with numpy and scipy")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)

# The sanitizer build (`make sanitize`) leaves out what it does not test: the
# monitor's browser UI (an npm build) and the FPGA cores (Verilator, yosys).
option(CADMUS_BUILD_WEB "Build the monitor's browser UI with npm" ON)
option(CADMUS_BUILD_HW "Build and test the FPGA cores (hw/)" ON)

add_subdirectory(src)
add_subdirectory(apps/cadmus)
if(CADMUS_BUILD_WEB AND EXISTS ${PROJECT_SOURCE_DIR}/web/CMakeLists.txt)
  add_subdirectory(web)  # the monitor's browser UI, built with npm when it is there
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/firmware/CMakeLists.txt)
  add_subdirectory(firmware)  # the controller-side C99 library and reference controller
endif()

option(CADMUS_BUILD_PYTHON "Build the Python module (docs/python.md)" ON)
if(CADMUS_BUILD_PYTHON)
  add_subdirectory(python)  # the `cadmus` Python module over the run API
endif()

include(CTest)
if(CADMUS_BUILD_HW)
  add_subdirectory(hw)  # the FPGA cores (hw/README.md): Verilator tests, iCE40 bitstream
endif()
if(BUILD_TESTING)
  add_subdirectory(tests)
  add_subdirectory(fuzz)  # fuzz targets: libFuzzer in `make sanitize`, corpus replays here
endif()

option(CADMUS_BUILD_BENCH "Build the benchmarks" ON)
if(CADMUS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
