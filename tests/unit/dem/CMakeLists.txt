# DEM engine unit tests (fast).
if(TARGET auger_dem)
  auger_add_test(dem_unit_material SOURCES test_material.cpp LIBS auger::dem)
  auger_add_test(dem_unit_hertz_mindlin SOURCES test_hertz_mindlin.cpp LIBS auger::dem)
  auger_add_test(dem_unit_mesh SOURCES test_mesh.cpp LIBS auger::dem)
  auger_add_test(dem_unit_system SOURCES test_system.cpp LIBS auger::dem)
  auger_add_test(dem_unit_scenario SOURCES test_scenario.cpp LIBS auger::dem)
  auger_add_test(dem_unit_screw_geometry SOURCES test_screw_geometry.cpp LIBS auger::dem)
endif()
