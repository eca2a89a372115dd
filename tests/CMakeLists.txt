# doctest suites, one folder per part; each folder's CMakeLists uses auger_add_test().
find_package(doctest REQUIRED)

# The shared REF-160 case for the test programs: the programs find it at run time
# (find_ref160_dir: AUGER_REF160_DIR, else next to the program), and a test program's folder is
# not the apps' one, so ctest names it. The checkout's shared/ first (a copy that carries it),
# else the one next to the checkout.
set(AUGER_TEST_REF160_DIR "")
foreach(dir ${PROJECT_SOURCE_DIR}/shared/cases/REF-160 ${PROJECT_SOURCE_DIR}/../shared/cases/REF-160)
  if(NOT AUGER_TEST_REF160_DIR AND EXISTS ${dir}/screw.stl.gz)
    get_filename_component(AUGER_TEST_REF160_DIR ${dir} ABSOLUTE)
  endif()
endforeach()

add_library(auger_doctest_main OBJECT doctest_main.cpp)
target_link_libraries(auger_doctest_main PUBLIC doctest::doctest)

# auger_add_test(<name> SOURCES <files> [LIBS <targets>] [LABELS <labels>] [TIMEOUT <s>] [MAY_SKIP])
# MAY_SKIP: the test cases of doctest suite "may_skip" (tests/skip.hpp) run as their own ctest
# entry <name>_may_skip, reported skipped when they call auger::test::skip().
function(auger_add_test name)
  cmake_parse_arguments(T "MAY_SKIP" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES} $<TARGET_OBJECTS:auger_doctest_main>)
  target_link_libraries(${name} PRIVATE doctest::doctest ${T_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  target_compile_definitions(${name} PRIVATE
    AUGER_SOURCE_DIR="${PROJECT_SOURCE_DIR}" AUGER_BINARY_DIR="${PROJECT_BINARY_DIR}")
  auger_set_warnings(${name})
  if(T_MAY_SKIP)
    add_test(NAME ${name} COMMAND ${name} --test-suite-exclude=may_skip)
    add_test(NAME ${name}_may_skip COMMAND ${name} --test-suite=may_skip)
  else()
    add_test(NAME ${name} COMMAND ${name})
  endif()
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT})
  if(T_MAY_SKIP)
    set_tests_properties(${name}_may_skip PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT} SKIP_RETURN_CODE 77)
  endif()
  if(AUGER_TEST_REF160_DIR)
    set_property(TEST ${name} APPEND PROPERTY ENVIRONMENT "AUGER_REF160_DIR=${AUGER_TEST_REF160_DIR}")
    if(T_MAY_SKIP)
      set_property(TEST ${name}_may_skip APPEND PROPERTY ENVIRONMENT "AUGER_REF160_DIR=${AUGER_TEST_REF160_DIR}")
    endif()
  endif()
endfunction()

# Cross builds (scripts/firmware-check.sh) take only the folders they can build: -DAUGER_TEST_PARTS=firmware.
set(AUGER_TEST_PARTS "unit/estimator;cli;unit/sweep;unit/theory;firmware;unit/dem;validation;unit/logger;fuzz;unit/diagnosis;regression"
    CACHE STRING "test folders to add, when they have a CMakeLists.txt")
foreach(part IN LISTS AUGER_TEST_PARTS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
# The regression part is golden/: its golden files, the tests that recompute them and their
# generator (golden/README.md).
if("regression" IN_LIST AUGER_TEST_PARTS)
  add_subdirectory(golden)
endif()

# The browser test needs the program and the page; it is outside AUGER_TEST_PARTS so that
# existing build folders pick it up, and skips itself where Chromium is not installed.
if(TARGET auger_web)
  add_subdirectory(browser)
endif()
