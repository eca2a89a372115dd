# DEM validation against analytic results and conservation laws (short versions, seconds each).
if(TARGET auger_dem)
  auger_add_test(dem_validation_impact SOURCES test_impact.cpp LIBS auger::dem LABELS "validation" TIMEOUT 300)
  auger_add_test(dem_validation_flow SOURCES test_flow_measures.cpp LIBS auger::dem LABELS "validation" TIMEOUT 300)
  auger_add_test(dem_validation_mesh SOURCES test_mesh_contact.cpp LIBS auger::dem LABELS "validation" TIMEOUT 600)
endif()
