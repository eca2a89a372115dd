# cmake --install: binaries, headers and a package config for find_package(auger).
include(CMakePackageConfigHelpers)

install(DIRECTORY estimator/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY firmware_api/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT augerTargets NAMESPACE auger:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/auger)

configure_package_config_file(cmake/augerConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/augerConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/auger)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/augerConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/augerConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/augerConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/auger)
