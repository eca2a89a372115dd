# Sweeps: cases, journal and resume, shards, and MPI ranks against a serial run, with a case
# runner whose answer is known in closed form.
if(NOT TARGET auger_sweep)
  return()
endif()
find_package(MPI COMPONENTS CXX)
auger_add_test(test_sweep SOURCES test_sweep.cpp LIBS auger::sweep)

add_executable(sweep_test_driver sweep_test_driver.cpp)
target_link_libraries(sweep_test_driver PRIVATE auger::sweep)
auger_set_warnings(sweep_test_driver)
if(MPI_CXX_FOUND)
  target_compile_definitions(sweep_test_driver PRIVATE AUGER_TEST_WITH_MPI)
endif()
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  add_test(NAME sweep_mpi_matches_serial
           COMMAND ${CMAKE_COMMAND} -DDRIVER=$<TARGET_FILE:sweep_test_driver> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                   -DSPEC=${CMAKE_CURRENT_SOURCE_DIR}/analytic.toml -DDIR=${CMAKE_CURRENT_BINARY_DIR}/mpi
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_matches_serial.cmake)
  set_tests_properties(sweep_mpi_matches_serial PROPERTIES LABELS "unit;mpi" TIMEOUT 120)
endif()
