# auger::dem: the DEM engine (particles, Hertz-Mindlin contacts, walls and meshes, periodic
# boundary), the REF-160 case, scenarios and the benchmark.
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(tomlplusplus REQUIRED)
find_package(ZLIB REQUIRED)

add_library(auger_dem
  src/material.cpp
  src/contact/registry.cpp
  src/heap_test.cpp
  src/calibrate.cpp
  src/calibrate_conveyor.cpp
  src/mesh.cpp
  src/gzip_io.cpp
  src/system.cpp
  src/core/contact_history.cpp
  src/core/neighbor_list.cpp
  src/core/wall_probe.cpp
  src/core/facet_rule.cpp
  src/core/forces.cpp
  src/core/integrator.cpp
  src/core/particle_set.cpp
  src/core/engine_checkpoint.cpp
  src/system_regions.cpp
  src/regions.cpp
  src/checkpoint.cpp
  src/fill_profile.cpp
  src/measure.cpp
  src/ref160.cpp
  src/scenario.cpp
  src/run_limits.cpp
  src/run_stop.cpp
  src/toml_keys.cpp
  src/scenario_parts.cpp
  src/scenario_mesh.cpp
  src/scenario_general.cpp
  src/scenario_file.cpp
  src/velocity_field.cpp
  src/conveyor_scenario.cpp
  src/conveyor_toml.cpp
  src/conveyor_plots.cpp
  src/vtk.cpp
  src/steady_state.cpp
  src/section_run.cpp
  src/section_checkpoint.cpp
  src/conveyor_case.cpp
  src/screw_geometry.cpp
  src/mesh_properties.cpp
  src/liggghts_export.cpp
  src/series_file.cpp
  src/contact_census.cpp
)
add_library(auger::dem ALIAS auger_dem)
target_include_directories(auger_dem PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(auger_dem PUBLIC auger::estimator OpenMP::OpenMP_CXX
  PRIVATE tomlplusplus::tomlplusplus ZLIB::ZLIB)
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
