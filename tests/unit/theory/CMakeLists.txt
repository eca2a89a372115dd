# Theory baselines, CEMA tables, speed suggestion, Pareto front, plots and the CLI range parser.
auger_add_test(test_theory SOURCES test_theory.cpp test_cema_tables.cpp LIBS auger::estimator_core)
auger_add_test(test_theory_table SOURCES test_theory_table.cpp LIBS auger::estimator)
auger_add_test(test_suggest SOURCES test_suggest.cpp LIBS auger::estimator)
auger_add_test(test_pareto SOURCES test_pareto.cpp LIBS auger::estimator)
auger_add_test(test_plot SOURCES test_plot.cpp LIBS auger::estimator MAY_SKIP)
auger_add_test(test_cli_util SOURCES test_cli_util.cpp ${PROJECT_SOURCE_DIR}/apps/cli_util.cpp LIBS auger::estimator)
target_include_directories(test_cli_util PRIVATE ${PROJECT_SOURCE_DIR}/apps)

# The commands end to end: the paper's numbers through `auger`, and the exit status of an
# unreachable flow.
if(TARGET auger)
  add_test(NAME cli_theory_basic_paper
    COMMAND auger theory --method basic --D 160 --d 70 --s 75 --L 4 --n 70 --psi 0.9 --c0 5.5
            --rho 1050 --json)
  # Q = 5.985 t/h, P = 0.3588 kW (hand calculation in test_theory.cpp).
  set_tests_properties(cli_theory_basic_paper PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "\"Q_tph\": 5\\.985[0-9]*,.*\"P_kW\": 0\\.358[78][0-9]*")
  add_test(NAME cli_theory_wrong_coefficient
    COMMAND auger theory --method basic --D 160 --d 70 --s 75 --n 70 --K 0.3)
  set_tests_properties(cli_theory_wrong_coefficient PROPERTIES LABELS unit WILL_FAIL TRUE)
  add_test(NAME cli_theory_wrong_coefficient_message
    COMMAND auger theory --method basic --D 160 --d 70 --s 75 --n 70 --K 0.3)
  set_tests_properties(cli_theory_wrong_coefficient_message PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "--K is not a coefficient of --method basic")
  add_test(NAME cli_theory_table
    COMMAND auger theory --method cema --D 150,200 --d 60 --s 100:200:50 --n 20:80:10
            -o ${CMAKE_CURRENT_BINARY_DIR}/cli_cema.csv)
  set_tests_properties(cli_theory_table PROPERTIES LABELS unit FIXTURES_SETUP cli_cema_table)
  add_test(NAME cli_suggest_unreachable
    COMMAND auger suggest --table ${CMAKE_CURRENT_BINARY_DIR}/cli_cema.csv --D 150 --d 60 --s 100
            --Q-required 100)
  set_tests_properties(cli_suggest_unreachable PROPERTIES LABELS unit WILL_FAIL TRUE
    FIXTURES_REQUIRED cli_cema_table)
  add_test(NAME cli_suggest_unreachable_message
    COMMAND auger suggest --table ${CMAKE_CURRENT_BINARY_DIR}/cli_cema.csv --D 150 --d 60 --s 100
            --Q-required 100)
  set_tests_properties(cli_suggest_unreachable_message PROPERTIES LABELS unit
    FIXTURES_REQUIRED cli_cema_table
    PASS_REGULAR_EXPRESSION "cannot be delivered.*the most it delivers is 2\\.24[0-9]* t/h at 80\\.0 rpm")
  add_test(NAME cli_suggest_json
    COMMAND auger suggest --table ${CMAKE_CURRENT_BINARY_DIR}/cli_cema.csv --D 150 --d 60 --s 100
            --Q-required 2 --json)
  set_tests_properties(cli_suggest_json PROPERTIES LABELS unit FIXTURES_REQUIRED cli_cema_table
    PASS_REGULAR_EXPRESSION "\"n_rpm\":.*\"Q_tph\":.*\"P_kW\":.*\"specific_energy_kWh_per_t\":")
  add_test(NAME cli_pareto_json
    COMMAND auger pareto --table ${CMAKE_CURRENT_BINARY_DIR}/cli_cema.csv --n-min 40 --n-max 60 --json)
  set_tests_properties(cli_pareto_json PROPERTIES LABELS unit FIXTURES_REQUIRED cli_cema_table
    PASS_REGULAR_EXPRESSION "\"front\":.*\"knee\":.*\"least_specific_energy\":")
endif()

# Theory table -> suggestion: the corrected basic method has the same P/Q at every speed, so the
# suggestion is the lowest speed that delivers: 3 t/h / 5.9851 t/h * 70 rpm = 35.088 rpm.
if(TARGET auger)
  add_test(NAME cli_theory_basic_table
    COMMAND auger theory --method basic --D 160 --d 70 --s 75 --n 20:70:10 --psi 0.9 --c0 5.5
            -o ${CMAKE_CURRENT_BINARY_DIR}/cli_basic.augtab)
  set_tests_properties(cli_theory_basic_table PROPERTIES LABELS unit FIXTURES_SETUP cli_basic_table)
  add_test(NAME cli_suggest_basic
    COMMAND auger suggest --table ${CMAKE_CURRENT_BINARY_DIR}/cli_basic.augtab --D 160 --d 70 --s 75
            --Q-required 3 --json)
  set_tests_properties(cli_suggest_basic PROPERTIES LABELS unit FIXTURES_REQUIRED cli_basic_table
    PASS_REGULAR_EXPRESSION "\"n_rpm\": 35\\.08[78][0-9]*,[^}]*\"Q_tph\": (3\\.0000|2\\.9999)[0-9]*,")
endif()
