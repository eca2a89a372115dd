# The two thin mains. `auger` needs the logger and diagnosis targets; `auger-dem` the DEM engine.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

add_executable(auger
  auger_main.cpp
  cmd_table.cpp
  cmd_predict.cpp
  cmd_theory.cpp
  cmd_suggest.cpp
  cmd_logger.cpp
  cmd_diagnose.cpp
  cmd_demo.cpp
)
target_link_libraries(auger PRIVATE auger::estimator CLI11::CLI11 nlohmann_json::nlohmann_json)
foreach(lib auger_logger auger_diagnosis)
  if(TARGET ${lib})
    target_link_libraries(auger PRIVATE ${lib})
  endif()
endforeach()
auger_set_warnings(auger)
install(TARGETS auger RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(AUGER_BUILD_DEM AND TARGET auger_dem)
  add_executable(auger-dem auger_dem_main.cpp)
  target_link_libraries(auger-dem PRIVATE auger::dem CLI11::CLI11)
  auger_set_warnings(auger-dem)
  install(TARGETS auger-dem RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
