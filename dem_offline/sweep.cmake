# auger::sweep: grids of cases run by a case runner into a table; MPI when Open MPI is there.
find_package(MPI COMPONENTS CXX)

add_library(auger_sweep src/sweep/sweep.cpp)
add_library(auger::sweep ALIAS auger_sweep)
target_include_directories(auger_sweep PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(auger_sweep PUBLIC auger::estimator PRIVATE tomlplusplus::tomlplusplus)
if(MPI_CXX_FOUND)
  target_link_libraries(auger_sweep PUBLIC MPI::MPI_CXX)
  target_compile_definitions(auger_sweep PRIVATE AUGER_HAVE_MPI)
endif()
auger_set_warnings(auger_sweep)
install(TARGETS auger_sweep EXPORT augerTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
