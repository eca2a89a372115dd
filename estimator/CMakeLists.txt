# auger::estimator_core (core/): the no-heap query path (table view, interpolation, effects,
# theory, speed suggestion, residual monitor) that the firmware API also builds for
# controllers. Its include folder holds only its own headers, so the core cannot reach a host
# header.
# auger::estimator (host/): adds the owning table and its CSV / .augtab files for the workstation.
add_library(auger_estimator_core
  core/src/status.cpp
  core/src/table_view.cpp
  core/src/interpolate.cpp
  core/src/effects.cpp
  core/src/efficiency.cpp
  core/src/estimator.cpp
  core/src/theory.cpp
  core/src/cema_tables.cpp
  core/src/suggest.cpp
  core/src/residual_monitor.cpp
)
add_library(auger::estimator_core ALIAS auger_estimator_core)
target_include_directories(auger_estimator_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/core/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
auger_set_warnings(auger_estimator_core)
target_compile_definitions(auger_estimator_core PUBLIC AUGER_MAX_AXES=${AUGER_MAX_AXES})
# Installed as auger::estimator_core and auger::estimator, the names used inside the build.
set_target_properties(auger_estimator_core PROPERTIES EXPORT_NAME estimator_core)

add_library(auger_estimator
  host/src/table.cpp
  host/src/theory_table.cpp
  host/src/pareto.cpp
  host/src/plot.cpp
  host/src/predict_bench.cpp
  host/src/loaded_model.cpp
  host/src/effect_text.cpp
  host/src/number_text.cpp
)
add_library(auger::estimator ALIAS auger_estimator)
set_target_properties(auger_estimator PROPERTIES EXPORT_NAME estimator)
target_include_directories(auger_estimator PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/host/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(auger_estimator PUBLIC auger_estimator_core)
auger_set_warnings(auger_estimator)

install(TARGETS auger_estimator_core auger_estimator EXPORT augerTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
