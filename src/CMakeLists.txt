# The library behind the command line, one target per layer (docs/architecture.md
# has the graph). Each layer sees only the headers of the layers it builds on:
# its public headers (include/cadmus/...) and private ones (src/<dir>/) are
# reached through a folder of links made here per layer, so an include against
# the grain (the link layer including the executive, say) does not compile.
# Sources are globbed per folder so that a model or a link can be added as one file.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET GLOBAL matio)
find_package(ZLIB REQUIRED)
# The Modbus TCP and RTU links frame their requests with libmodbus.
pkg_check_modules(MODBUS REQUIRED IMPORTED_TARGET GLOBAL libmodbus)

set(cadmus_include ${PROJECT_SOURCE_DIR}/include/cadmus)

# cadmus_layer(NAME [SHARED] SOURCES ... PUBLIC_HEADERS ... PRIVATE_DIRS ... DEPENDS ... LIBS ...)
# PUBLIC_HEADERS are paths under include/cadmus (a folder or one file); PRIVATE_DIRS
# folders under src/ whose headers the layers above may include as "dir/file.hpp".
function(cadmus_layer name)
  cmake_parse_arguments(L "SHARED" "" "SOURCES;PUBLIC_HEADERS;PRIVATE_DIRS;DEPENDS;LIBS" ${ARGN})
  set(public ${CMAKE_BINARY_DIR}/layers/${name}/public)
  set(private ${CMAKE_BINARY_DIR}/layers/${name}/private)
  file(REMOVE_RECURSE ${CMAKE_BINARY_DIR}/layers/${name})
  file(MAKE_DIRECTORY ${public}/cadmus ${private})
  foreach(h ${L_PUBLIC_HEADERS})
    get_filename_component(parent ${public}/cadmus/${h} DIRECTORY)
    file(MAKE_DIRECTORY ${parent})
    file(CREATE_LINK ${cadmus_include}/${h} ${public}/cadmus/${h} SYMBOLIC)
  endforeach()
  foreach(d ${L_PRIVATE_DIRS})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${d} ${private}/${d} SYMBOLIC)
  endforeach()
  if(L_SHARED)
    add_library(cadmus_${name} SHARED ${L_SOURCES})
  else()
    add_library(cadmus_${name} STATIC ${L_SOURCES})
    set_target_properties(cadmus_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
  target_include_directories(cadmus_${name} PUBLIC ${public})
  add_library(cadmus_${name}_private INTERFACE)
  target_include_directories(cadmus_${name}_private INTERFACE ${private})
  foreach(dep ${L_DEPENDS})
    target_link_libraries(cadmus_${name} PUBLIC cadmus_${dep})
    target_link_libraries(cadmus_${name}_private INTERFACE cadmus_${dep}_private)
  endforeach()
  target_link_libraries(cadmus_${name} PRIVATE cadmus_${name}_private cadmus_warnings ${L_LIBS})
endfunction()

macro(sources_of var)
  file(GLOB ${var} CONFIGURE_DEPENDS ${ARGN})
endmacro()

# core: the solvers and the model library. Shared, because compiled plants link
# against it: their equations may call the parts that are not header-only.
sources_of(core_sources solve/*.cpp model/*.cpp)
cadmus_layer(core SHARED SOURCES ${core_sources}
  PUBLIC_HEADERS error.hpp solve model
  LIBS Eigen3::Eigen fmt::fmt)
# The error category is the same object for every library and plant.
target_link_libraries(cadmus_core PUBLIC Eigen3::Eigen)
# The same objects once more as an archive: what a plant that runs inside another
# program links, its symbols hidden (an exported FMU's plant, BuildOptions::self_contained).
add_library(cadmus_core_embed STATIC $<TARGET_OBJECTS:cadmus_core>)
set_target_properties(cadmus_core_embed PROPERTIES LINKER_LANGUAGE CXX)

# plant: a compiled plant loaded, its variables as handles.
cadmus_layer(plant SOURCES plant/plant.cpp
  PUBLIC_HEADERS plant
  DEPENDS core LIBS fmt::fmt ${CMAKE_DL_LIBS})

# plantdef: plant.yaml checked, generated, compiled and cached.
sources_of(plantdef_sources plantdef/*.cpp common/*.cpp)
cadmus_layer(plantdef SOURCES ${plantdef_sources}
  PUBLIC_HEADERS plantdef
  PRIVATE_DIRS plantdef common
  DEPENDS plant LIBS yaml-cpp fmt::fmt)
# Generated plants are compiled against the public headers where they are.
target_compile_definitions(cadmus_plantdef PRIVATE CADMUS_INCLUDE_DIR="${PROJECT_SOURCE_DIR}/include"
  CADMUS_LIBRARY_DIR="$<TARGET_FILE_DIR:cadmus_core>")

# emulate: encoder, PWM receivers, input signaller.
sources_of(emulate_sources emulate/*.cpp)
cadmus_layer(emulate SOURCES ${emulate_sources} PUBLIC_HEADERS emulate DEPENDS core)

# verilated: the FPGA cores (hw/rtl) as Verilator models behind emulate's line
# interfaces, for a scenario's `emulator: {verilated: ...}` (hw/README.md). Without
# Verilator, or with CADMUS_BUILD_HW off, the layer has none and refuses every request.
set(CADMUS_HW_PWM_PERIODS 50000 12000 CACHE STRING
  "PWM periods in clock ticks (a list) the Verilated pwm_receiver is built for")
if(CADMUS_BUILD_HW)
  find_package(verilator HINTS $ENV{VERILATOR_ROOT} /usr/share/verilator QUIET)
endif()
if(CADMUS_BUILD_HW AND verilator_FOUND)
  include(verilated/models.cmake)  # cadmus_verilated_models and verilated/pwm_models.cpp
  cadmus_layer(verilated SOURCES verilated/cores.cpp verilated/verilated_encoder.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/verilated/pwm_models.cpp
    PUBLIC_HEADERS verilated DEPENDS emulate LIBS fmt::fmt cadmus_verilated_models)
  target_include_directories(cadmus_verilated PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/verilated)
  target_compile_definitions(cadmus_verilated PRIVATE
    CADMUS_CORE_ENCODER_TICKS=${CADMUS_CORE_ENCODER_TICKS}
    CADMUS_CORE_ENCODER_POS_WIDTH=${CADMUS_CORE_ENCODER_POS_WIDTH})
else()
  cadmus_layer(verilated SOURCES verilated/no_cores.cpp PUBLIC_HEADERS verilated DEPENDS emulate)
endif()

# link: register map, Protoc16 over a serial line, UDP framing.
sources_of(link_sources link/*.cpp)
cadmus_layer(link SOURCES ${link_sources} PUBLIC_HEADERS link DEPENDS emulate verilated
  LIBS fmt::fmt PkgConfig::MODBUS)

# record: the record sink interface, the binary log, its exports.
sources_of(record_sources record/*.cpp)
set(record_owned run/record_sink.hpp run/spsc_queue.hpp run/spsc_ring.hpp)
cadmus_layer(record SOURCES ${record_sources}
  PUBLIC_HEADERS record ${record_owned}
  PRIVATE_DIRS record
  DEPENDS plant LIBS fmt::fmt PkgConfig::MATIO ZLIB::ZLIB)

# scenario: scenario.yaml read into a ScenarioSpec.
sources_of(scenario_sources scenario/*.cpp)
cadmus_layer(scenario SOURCES ${scenario_sources}
  PRIVATE_DIRS scenario
  DEPENDS plantdef link LIBS yaml-cpp fmt::fmt)

# run: the executive and its clocks, a scenario bound to a plant, the score,
# the controller program, the live CSV.
sources_of(run_sources run/*.cpp)
file(GLOB run_headers RELATIVE ${cadmus_include} ${cadmus_include}/run/*.hpp)
list(REMOVE_ITEM run_headers ${record_owned})
cadmus_layer(run SOURCES ${run_sources}
  PUBLIC_HEADERS ${run_headers}
  PRIVATE_DIRS run
  DEPENDS scenario record link emulate LIBS fmt::fmt)
target_compile_definitions(cadmus_run PRIVATE CADMUS_FIRMWARE_BIN_DIR="${PROJECT_BINARY_DIR}/firmware")

# monitor: the browser monitor's server.
sources_of(monitor_sources monitor/*.cpp)
cadmus_layer(monitor SOURCES ${monitor_sources}
  PUBLIC_HEADERS monitor
  PRIVATE_DIRS monitor
  DEPENDS run LIBS fmt::fmt)

# fmi: an FMU (FMI 2.0 or 3.0) unpacked with libzip, its modelDescription.xml
# read with pugixml, its binary loaded and presented as a plant (docs/fmi.md).
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET GLOBAL libzip)
find_package(pugixml REQUIRED)
sources_of(fmi_sources fmi/*.cpp)
cadmus_layer(fmi SOURCES ${fmi_sources}
  PUBLIC_HEADERS fmi
  PRIVATE_DIRS fmi
  DEPENDS plant plantdef LIBS fmt::fmt PkgConfig::LIBZIP pugixml::pugixml ${CMAKE_DL_LIBS})
# An exported FMU's binary: plain C over the plant interface, one per FMI version.
foreach(v 2 3)
  add_library(cadmus_fmu_wrapper_fmi${v} MODULE fmu_wrapper/fmu_wrapper.c)
  target_compile_definitions(cadmus_fmu_wrapper_fmi${v} PRIVATE FMI_VERSION=${v})
  target_include_directories(cadmus_fmu_wrapper_fmi${v} PRIVATE ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(cadmus_fmu_wrapper_fmi${v} PRIVATE -Wall -Wextra -Werror)
  set_target_properties(cadmus_fmu_wrapper_fmi${v} PROPERTIES PREFIX "" C_STANDARD 99 C_VISIBILITY_PRESET hidden)
  target_link_libraries(cadmus_fmu_wrapper_fmi${v} PRIVATE m ${CMAKE_DL_LIBS})
  add_dependencies(cadmus_fmi cadmus_fmu_wrapper_fmi${v} cadmus_core_embed)
endforeach()
target_compile_definitions(cadmus_fmi PRIVATE CADMUS_FMU_WRAPPER_DIR="${CMAKE_CURRENT_BINARY_DIR}")

# session: one run as a library (docs/api.md); what the command line uses.
sources_of(session_sources session/*.cpp)
cadmus_layer(session SOURCES ${session_sources}
  PUBLIC_HEADERS session.hpp
  PRIVATE_DIRS session
  DEPENDS monitor run fmi LIBS fmt::fmt)
target_compile_definitions(cadmus_session PRIVATE CADMUS_WEB_ROOT="${PROJECT_BINARY_DIR}/web/dist"
  CADMUS_FIRMWARE_BIN_DIR="${PROJECT_BINARY_DIR}/firmware")

# campaign: many runs of one scenario (docs/campaigns.md): the campaign file,
# the runs' seeds and results, the local worker pool and the Slurm backend.
sources_of(campaign_sources campaign/*.cpp)
cadmus_layer(campaign SOURCES ${campaign_sources}
  PUBLIC_HEADERS campaign
  PRIVATE_DIRS campaign
  DEPENDS session LIBS yaml-cpp fmt::fmt)

# Tests and benchmarks reach into every layer, private headers included.
add_library(cadmus_all INTERFACE)
target_link_libraries(cadmus_all INTERFACE cadmus_session cadmus_session_private
  cadmus_campaign cadmus_campaign_private)
