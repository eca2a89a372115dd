# The two thin mains. `auger` gains the logger and diagnosis commands when those targets are
# built (AUGER_BUILD_LOGGER); `auger-dem` needs the DEM engine.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

add_executable(auger
  auger_main.cpp
  cmd_table.cpp
  cmd_predict.cpp
  cmd_theory.cpp
  cmd_compare.cpp
  cmd_suggest.cpp
  cli_util.cpp
  cmd_demo.cpp
)
target_link_libraries(auger PRIVATE auger::estimator CLI11::CLI11 nlohmann_json::nlohmann_json)
if(TARGET auger_logger)
  target_sources(auger PRIVATE cmd_logger.cpp)
  target_link_libraries(auger PRIVATE auger_logger)
  target_compile_definitions(auger PRIVATE AUGER_HAVE_LOGGER)
endif()
if(TARGET auger_web)
  find_package(Boost REQUIRED)
  target_sources(auger PRIVATE cmd_serve.cpp)
  target_link_libraries(auger PRIVATE auger_web Boost::headers)
  target_compile_definitions(auger PRIVATE AUGER_HAVE_WEB)
endif()
if(TARGET auger_diagnosis)
  target_sources(auger PRIVATE cmd_diagnose.cpp)
  target_link_libraries(auger PRIVATE auger_diagnosis)
  target_compile_definitions(auger PRIVATE AUGER_HAVE_DIAGNOSIS)
endif()
auger_set_warnings(auger)
install(TARGETS auger RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(AUGER_BUILD_DEM AND TARGET auger_dem)
  add_executable(auger-dem auger_dem_main.cpp dem_bench_cmd.cpp dem_run_cmd.cpp dem_sweep_cmd.cpp dem_export_cmd.cpp
    dem_series_cmd.cpp dem_check_cmd.cpp dem_mesh_cmd.cpp dem_calibrate_cmd.cpp dem_calibrate_conveyor_cmd.cpp dem_contacts_cmd.cpp cli_util.cpp)
  target_link_libraries(auger-dem PRIVATE auger::dem CLI11::CLI11 nlohmann_json::nlohmann_json)
  # The engine version and the source revision go into each table's provenance.
  set(version_header ${CMAKE_CURRENT_BINARY_DIR}/generated/auger_dem_version.h)
  add_custom_target(auger_dem_version
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${version_header}
            -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/source_revision.cmake
    BYPRODUCTS ${version_header}
    COMMENT "source revision for the tables' provenance")
  add_dependencies(auger-dem auger_dem_version)
  target_include_directories(auger-dem PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
  if(TARGET MPI::MPI_CXX)
    target_compile_definitions(auger-dem PRIVATE AUGER_HAVE_MPI)
  endif()
  auger_set_warnings(auger-dem)
  install(TARGETS auger-dem RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
