# Firmware API tests (label "firmware"): the C99 API test and the example controller loop
# (compiled as C99 with -Wconversion -Werror), the differential test C API vs C++ estimator,
# and the grep for identifiers that firmware sources must not use. scripts/firmware-check.sh
# runs them on the host and, cross-built, under qemu-aarch64.
if(NOT TARGET auger_fw)
  return()
endif()

set(_fw_src ${PROJECT_SOURCE_DIR}/firmware_api)
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/gen)

# Table blobs as C arrays, made at build time with auger::Table + encode_augtab (under the
# cross-compiling emulator when cross-building).
add_executable(auger_fw_make_blobs make_blobs.cpp)
target_link_libraries(auger_fw_make_blobs PRIVATE auger::estimator)
target_include_directories(auger_fw_make_blobs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
auger_set_warnings(auger_fw_make_blobs)
add_custom_command(
  OUTPUT ${_gen}/fw_blobs.h ${_gen}/fw_blobs.c ${_gen}/port_table.c
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_gen}
  COMMAND auger_fw_make_blobs ${_gen}
  DEPENDS auger_fw_make_blobs
  COMMENT "Generating the firmware tests' table blobs")
add_custom_target(auger_fw_test_blobs DEPENDS ${_gen}/fw_blobs.h ${_gen}/fw_blobs.c ${_gen}/port_table.c)

function(auger_fw_c99_test name)
  cmake_parse_arguments(T "" "" "SOURCES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  add_dependencies(${name} auger_fw_test_blobs)
  target_include_directories(${name} PRIVATE ${_gen} ${CMAKE_CURRENT_SOURCE_DIR} ${_fw_src}/port/blank)
  target_link_libraries(${name} PRIVATE auger::fw m)
  set_target_properties(${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  auger_set_warnings(${name})
  target_compile_options(${name} PRIVATE -Wconversion -Wsign-conversion -Werror)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "unit;firmware" TIMEOUT 120)
endfunction()

auger_fw_c99_test(fw_api_test SOURCES fw_api_test.c ${_gen}/fw_blobs.c)
# The speed suggestion alone: skipped (exit 77) in a build without it.
add_test(NAME fw_api_test_suggest COMMAND fw_api_test suggest)
set_tests_properties(fw_api_test_suggest PROPERTIES LABELS "unit;firmware" TIMEOUT 120 SKIP_RETURN_CODE 77)
auger_fw_c99_test(fw_example_test SOURCES ${_fw_src}/examples/controller_loop.c sim_port.c ${_gen}/port_table.c)

auger_add_test(fw_differential_test SOURCES fw_differential_test.cpp
  LIBS auger::fw auger::estimator LABELS "unit;firmware" TIMEOUT 120)
target_include_directories(fw_differential_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fw_differential_test PRIVATE AUGER_FW_HAVE_SUGGEST=${AUGER_FW_HAVE_SUGGEST})

# No heap, no printing, no exceptions in the firmware sources (comments and strings aside).
add_test(NAME fw_banned_identifiers
  COMMAND ${CMAKE_COMMAND} -DROOT=${_fw_src} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_banned.cmake)
# The same for the estimator core that the firmware links (estimator/core: src/ and include/).
add_test(NAME core_banned_identifiers
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}/estimator/core -P
          ${CMAKE_CURRENT_SOURCE_DIR}/check_banned.cmake)
# The check itself must be able to fail: a fixture that uses malloc, printf and throw.
add_test(NAME fw_banned_identifiers_selftest
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/banned_fixture -P
          ${CMAKE_CURRENT_SOURCE_DIR}/check_banned.cmake)
set_tests_properties(fw_banned_identifiers core_banned_identifiers fw_banned_identifiers_selftest PROPERTIES
  LABELS "unit;firmware" TIMEOUT 60)
set_tests_properties(fw_banned_identifiers_selftest PROPERTIES WILL_FAIL TRUE)
