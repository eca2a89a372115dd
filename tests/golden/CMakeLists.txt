# Golden regression tests of the DEM (README.md): one file per contact law and a short REF-160
# digest, the tests that recompute them and dem_golden_write, which regenerates them.
if(TARGET auger_dem)
  add_library(auger_dem_golden STATIC golden_file.cpp contact_golden.cpp ref160_golden.cpp)
  target_link_libraries(auger_dem_golden PUBLIC auger::dem)
  target_include_directories(auger_dem_golden PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(auger_dem_golden PRIVATE AUGER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  auger_set_warnings(auger_dem_golden)

  add_executable(dem_golden_write write_golden.cpp)
  target_link_libraries(dem_golden_write PRIVATE auger_dem_golden)
  auger_set_warnings(dem_golden_write)

  auger_add_test(dem_golden_contact SOURCES test_golden_contact.cpp LIBS auger_dem_golden LABELS "unit;regression")
  # Two REF-160 runs of 200 steps (about 2 s in Release); skipped (77) without the shared case.
  auger_add_test(dem_golden_ref160_short SOURCES test_golden_ref160_short.cpp LIBS auger_dem_golden
                 LABELS "validation;regression" TIMEOUT 600)
  set_tests_properties(dem_golden_ref160_short PROPERTIES SKIP_RETURN_CODE 77)
endif()
