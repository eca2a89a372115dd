# auger::diagnosis: measured records (CSV and the logger's SQLite database), the hidden-effect
# generator, the table of what the diagnosis knows of each effect, the effect fits, model
# selection, the extended model and the report.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(auger_diagnosis
  src/diagnosis/measured.cpp
  src/diagnosis/speed_curve.cpp
  src/diagnosis/generator.cpp
  src/diagnosis/effect_descriptor.cpp
  src/diagnosis/effects_fit.cpp
  src/diagnosis/selection.cpp
  src/diagnosis/diagnose.cpp
  src/diagnosis/report.cpp
  src/diagnosis/bench_suite.cpp
)
add_library(auger::diagnosis ALIAS auger_diagnosis)
target_include_directories(auger_diagnosis PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(auger_diagnosis
  PUBLIC auger::estimator
  PRIVATE Eigen3::Eigen SQLite::SQLite3 nlohmann_json::nlohmann_json)
auger_set_warnings(auger_diagnosis)

install(TARGETS auger_diagnosis EXPORT augerTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/auger/diagnosis DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/auger)
