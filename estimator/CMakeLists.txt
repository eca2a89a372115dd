# auger::estimator_core: the no-heap query path (table view, interpolation, effects, theory,
# speed suggestion) that the firmware API also builds for controllers.
# auger::estimator: adds the owning table and its CSV / .augtab files for the workstation.
add_library(auger_estimator_core
  src/status.cpp
  src/table_view.cpp
  src/interpolate.cpp
  src/effects.cpp
  src/efficiency.cpp
  src/estimator.cpp
  src/theory.cpp
  src/cema_tables.cpp
  src/suggest.cpp
)
add_library(auger::estimator_core ALIAS auger_estimator_core)
target_include_directories(auger_estimator_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
auger_set_warnings(auger_estimator_core)
target_compile_definitions(auger_estimator_core PUBLIC AUGER_MAX_AXES=${AUGER_MAX_AXES})
# Installed as auger::estimator_core and auger::estimator, the names used inside the build.
set_target_properties(auger_estimator_core PROPERTIES EXPORT_NAME estimator_core)

add_library(auger_estimator
  src/table.cpp
  src/theory_table.cpp
  src/pareto.cpp
  src/plot.cpp
  src/predict_bench.cpp
  src/loaded_model.cpp
)
add_library(auger::estimator ALIAS auger_estimator)
set_target_properties(auger_estimator PROPERTIES EXPORT_NAME estimator)
target_link_libraries(auger_estimator PUBLIC auger_estimator_core)
auger_set_warnings(auger_estimator)

install(TARGETS auger_estimator_core auger_estimator EXPORT augerTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
