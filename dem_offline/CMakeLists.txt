# auger::dem: the DEM engine (particles, Hertz-Mindlin contacts, walls and meshes, periodic
# boundary), the REF-160 case, scenarios and the benchmark.
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(tomlplusplus REQUIRED)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json REQUIRED)  # the calibration's JSON report

add_library(auger_dem
  src/contact/material.cpp
  src/contact/registry.cpp
  src/calibration/heap_test.cpp
  src/calibration/calibrate.cpp
  src/calibration/calibrate_conveyor.cpp
  src/walls/mesh.cpp
  src/io/gzip_io.cpp
  src/core/system.cpp
  src/core/contact_history.cpp
  src/core/neighbor_list.cpp
  src/core/wall_probe.cpp
  src/core/facet_rule.cpp
  src/core/forces.cpp
  src/core/integrator.cpp
  src/core/particle_set.cpp
  src/core/engine_checkpoint.cpp
  src/core/system_regions.cpp
  src/regions/regions.cpp
  src/core/checkpoint.cpp
  src/measure/fill_profile.cpp
  src/measure/measure.cpp
  src/scenario/ref160.cpp
  src/scenario/scenario.cpp
  src/core/run_limits.cpp
  src/core/run_stop.cpp
  src/scenario/toml_keys.cpp
  src/scenario/scenario_parts.cpp
  src/scenario/scenario_mesh.cpp
  src/scenario/scenario_general.cpp
  src/scenario/scenario_file.cpp
  src/measure/velocity_field.cpp
  src/scenario/conveyor_scenario.cpp
  src/scenario/conveyor_toml.cpp
  src/scenario/conveyor_plots.cpp
  src/io/vtk.cpp
  src/measure/steady_state.cpp
  src/scenario/section_run.cpp
  src/scenario/section_checkpoint.cpp
  src/scenario/conveyor_case.cpp
  src/walls/screw_geometry.cpp
  src/walls/mesh_properties.cpp
  src/io/liggghts_export.cpp
  src/measure/series_file.cpp
  src/measure/contact_census.cpp
)
add_library(auger::dem ALIAS auger_dem)
target_include_directories(auger_dem PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(auger_dem PUBLIC auger::estimator OpenMP::OpenMP_CXX
  PRIVATE tomlplusplus::tomlplusplus ZLIB::ZLIB nlohmann_json::nlohmann_json)
auger_set_warnings(auger_dem)
# The engine never reads errno after sqrt: without it every sqrt of the contact laws carries a
# test and a branch to the libm call that would set errno. Results are unchanged (bit for bit).
target_compile_options(auger_dem PRIVATE -fno-math-errno)
# No source path is compiled in: the shared REF-160 case is found at run time (find_ref160_dir,
# ref160.hpp: AUGER_REF160_DIR, else next to the program).

install(TARGETS auger_dem EXPORT augerTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# Sweeps into tables (cases, journal, shards, MPI): its own target, so that it is tested with
# any case runner.
include(${CMAKE_CURRENT_SOURCE_DIR}/sweep.cmake)
target_link_libraries(auger_dem PUBLIC auger::sweep)
