# cmake --install: binaries, headers and a package config for find_package(auger).
include(CMakePackageConfigHelpers)

install(DIRECTORY estimator/core/include/ estimator/host/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY firmware_api/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT augerTargets NAMESPACE auger:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/auger)

# The static libraries carry their private dependencies to whoever links them: the package
# finds those again for the parts this build has.
set(AUGER_CONFIG_DEPENDENCIES "")
macro(auger_config_dependency)
  string(APPEND AUGER_CONFIG_DEPENDENCIES "find_dependency(${ARGN})\n")
endmacro()
if(TARGET auger_dem)
  auger_config_dependency(OpenMP COMPONENTS CXX)
  auger_config_dependency(tomlplusplus)
  auger_config_dependency(nlohmann_json)
  auger_config_dependency(ZLIB)
  if(TARGET MPI::MPI_CXX)
    auger_config_dependency(MPI COMPONENTS CXX)
  endif()
endif()
if(TARGET auger_logger)
  auger_config_dependency(Threads)
  auger_config_dependency(Boost)
  auger_config_dependency(SQLite3)
  auger_config_dependency(tomlplusplus)
  auger_config_dependency(nlohmann_json)
  auger_config_dependency(ZLIB)
endif()
if(TARGET auger_diagnosis)
  auger_config_dependency(Eigen3)
  auger_config_dependency(SQLite3)
  auger_config_dependency(nlohmann_json)
endif()

configure_package_config_file(cmake/augerConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/augerConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/auger)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/augerConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/augerConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/augerConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/auger)
