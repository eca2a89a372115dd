# DEM validation against analytic results and conservation laws (short versions, seconds each).
if(TARGET auger_dem)
  auger_add_test(dem_validation_impact SOURCES test_impact.cpp LIBS auger::dem LABELS "validation" TIMEOUT 300)
  auger_add_test(dem_validation_flow SOURCES test_flow_measures.cpp LIBS auger::dem LABELS "validation" TIMEOUT 300)
  auger_add_test(dem_validation_mesh SOURCES test_mesh_contact.cpp LIBS auger::dem LABELS "validation" TIMEOUT 600)
  auger_add_test(dem_validation_rolling_cohesion SOURCES test_rolling_cohesion.cpp LIBS auger::dem LABELS "validation" TIMEOUT 300)
  # Short heap (800 spheres, about a minute); AUGER_DEM_LONG=1 runs 8000 (minutes).
  auger_add_test(dem_validation_heap SOURCES test_heap.cpp LIBS auger::dem LABELS "validation" TIMEOUT 900)
endif()
