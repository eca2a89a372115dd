# The diagnosis: measured records, the table of effects, generator, fits, selection, hidden-effect
# rates, the CLI.
if(TARGET auger_diagnosis)
  auger_add_test(test_diag_measured SOURCES test_measured.cpp LIBS auger::diagnosis)
  auger_add_test(test_diag_descriptor SOURCES test_effect_descriptor.cpp LIBS auger::diagnosis)
  auger_add_test(test_diag_fit SOURCES test_fit.cpp LIBS auger::diagnosis)
  auger_add_test(test_diag_solvers SOURCES test_solvers.cpp LIBS auger::diagnosis)
  auger_add_test(test_diag_selection SOURCES test_selection.cpp LIBS auger::diagnosis)
  find_package(nlohmann_json REQUIRED)
  auger_add_test(test_diag_diagnose SOURCES test_diagnose.cpp LIBS auger::diagnosis nlohmann_json::nlohmann_json)

  # The harder set: 36 of its records in CI (about 15-30 s on 2 cores); AUGER_DIAG_SUITE=240 for all.
  auger_add_test(test_diag_suite SOURCES test_suite.cpp LIBS auger::diagnosis TIMEOUT 600)

  # The rates over seeds: one executable, one ctest entry per scenario group so that they run
  # in parallel (ctest -j).
  add_executable(test_diag_rates test_rates.cpp $<TARGET_OBJECTS:auger_doctest_main>)
  target_link_libraries(test_diag_rates PRIVATE doctest::doctest auger::diagnosis)
  auger_set_warnings(test_diag_rates)
  foreach(case clean fill_level inlet_limit flight_wear aeration hopper_shear material_change
          drive_losses scale_gain scale_lag inlet_limit+hopper_shear fill_level+scale_lag
          smooth_knee curved_wear ramp_change)
    string(REPLACE "+" "_and_" tname "${case}")
    add_test(NAME test_diag_rates_${tname} COMMAND test_diag_rates "--test-case=rates: ${case}")
    set_tests_properties(test_diag_rates_${tname} PROPERTIES LABELS unit TIMEOUT 300)
  endforeach()
  add_test(NAME test_diag_rates_ramp_change_extra COMMAND test_diag_rates "--test-case=rates: ramp_change extra*")
  set_tests_properties(test_diag_rates_ramp_change_extra PROPERTIES LABELS unit TIMEOUT 300)

  if(TARGET auger)
    find_package(nlohmann_json REQUIRED)
    auger_add_test(test_diag_cli SOURCES test_cli.cpp LIBS auger::diagnosis nlohmann_json::nlohmann_json)
    target_compile_definitions(test_diag_cli PRIVATE AUGER_CLI="$<TARGET_FILE:auger>")
    add_dependencies(test_diag_cli auger)
  endif()
endif()
