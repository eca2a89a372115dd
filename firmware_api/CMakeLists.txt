# auger::fw: the C99 API (include/auger_fw.h) over the estimator core, for controllers.
# Built on the host, cross-built for aarch64 Linux and bare-metal Cortex-M4 (cmake/ holds the
# toolchain files; scripts/firmware-check.sh builds and checks each of them).

# The speed suggestion is the core's (suggest.cpp); a core built without it leaves the entry
# point answering AUGER_FW_E_UNSUPPORTED.
set(_fw_sources src/auger_fw.cpp)
set(_fw_have_suggest 0)
get_target_property(_core_sources auger_estimator_core SOURCES)
if(_core_sources MATCHES "suggest\\.cpp")
  set(_fw_have_suggest 1)
endif()

add_library(auger_fw ${_fw_sources})
add_library(auger::fw ALIAS auger_fw)
target_include_directories(auger_fw PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(auger_fw PUBLIC auger_estimator_core)
target_compile_definitions(auger_fw PRIVATE AUGER_FW_HAVE_SUGGEST=${_fw_have_suggest})
auger_set_warnings(auger_fw)
# The shim converts between C and C++ types at every call: no silent narrowing.
target_compile_options(auger_fw PRIVATE -Wconversion -Wsign-conversion)
set(AUGER_FW_HAVE_SUGGEST ${_fw_have_suggest} CACHE INTERNAL "auger_fw has the speed suggestion")

# Exported as auger::fw, the name used inside the build.
set_target_properties(auger_fw PROPERTIES EXPORT_NAME fw)
install(TARGETS auger_fw EXPORT augerTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/auger_fw.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# The template port (port/blank), which the example controller loop (examples/) runs on. The
# host and aarch64 builds of the example are in tests/firmware, with a simulated plant port.
add_library(auger_fw_port_blank STATIC port/blank/auger_port_blank.c)
target_include_directories(auger_fw_port_blank PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/port/blank)
target_link_libraries(auger_fw_port_blank PUBLIC auger_fw)
auger_set_warnings(auger_fw_port_blank)

# Bare-metal Cortex-M4 image: the example loop, the blank port, a startup file and a linker
# script, with a table blob given as a generated C file (AUGER_FW_IMAGE_TABLE_C, made on the
# host by tests/firmware's blob tool). Built only when asked for by target name.
set(AUGER_FW_IMAGE_TABLE_C "" CACHE FILEPATH "C file defining auger_example_table[] for the MCU image")
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  # Bare metal: absolute code (the top level asks for PIC, which would add a GOT and move the
  # core's const tables of pointers from flash to RAM).
  set_target_properties(auger_estimator_core auger_fw auger_fw_port_blank PROPERTIES
    POSITION_INDEPENDENT_CODE OFF)
endif()
if(CMAKE_SYSTEM_NAME STREQUAL "Generic" AND AUGER_FW_IMAGE_TABLE_C)
  add_executable(auger_fw_m4.elf EXCLUDE_FROM_ALL
    examples/controller_loop.c
    port/cortex_m4/startup.c
    ${AUGER_FW_IMAGE_TABLE_C})
  target_link_libraries(auger_fw_m4.elf PRIVATE auger_fw_port_blank auger_fw)
  target_link_options(auger_fw_m4.elf PRIVATE
    -T${CMAKE_CURRENT_SOURCE_DIR}/port/cortex_m4/cortex_m4.ld
    -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/auger_fw_m4.map)
  set_target_properties(auger_fw_m4.elf PROPERTIES
    LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/port/cortex_m4/cortex_m4.ld)
  set_target_properties(auger_fw_m4.elf PROPERTIES POSITION_INDEPENDENT_CODE OFF)
  auger_set_warnings(auger_fw_m4.elf)
endif()
