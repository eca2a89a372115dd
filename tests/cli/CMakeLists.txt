# The `auger` commands end to end: each runs the real program on a small table written by the
# test itself and checks what it prints (or that it fails, and why).
if(NOT TARGET auger)
  return()
endif()

set(cli_dir ${CMAKE_CURRENT_BINARY_DIR})
file(WRITE ${cli_dir}/speed.csv
  "# L_m: 4\n"
  "D_mm,d_mm,s_mm,n_rpm,Q_tph,P_kW\n"
  "160,70,75,20,2,0.1\n"
  "160,70,75,70,7,0.35\n")
# The same with a bulk density and the DEM efficiency channels (standard errors 2 % and 4 %).
file(WRITE ${cli_dir}/dense.csv
  "# L_m: 4\n# bulk_density_kg_m3: 1000\n"
  "D_mm,d_mm,s_mm,n_rpm,Q_tph,P_kW,eta_v,eta_v_std,E_kWh_per_t,E_std_kWh_per_t\n"
  "160,70,75,20,2,0.1,1.4,0.028,0.05,0.002\n"
  "160,70,75,70,7,0.35,1.4,0.028,0.05,0.002\n")
file(WRITE ${cli_dir}/gap.csv
  "D_mm,d_mm,s_mm,n_rpm,Q_tph,P_kW\n"
  "150,60,100,20,1,0.1\n150,60,100,50,2,0.2\n200,60,100,20,3,0.3\n")

function(auger_cli_test name)
  cmake_parse_arguments(T "WILL_FAIL" "PASS;FAIL" "ARGS" ${ARGN})
  add_test(NAME cli_${name} COMMAND auger ${T_ARGS} WORKING_DIRECTORY ${cli_dir})
  set_tests_properties(cli_${name} PROPERTIES LABELS cli)
  if(T_PASS)
    set_tests_properties(cli_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${T_PASS}")
  endif()
  if(T_FAIL)
    set_tests_properties(cli_${name} PROPERTIES FAIL_REGULAR_EXPRESSION "${T_FAIL}")
  endif()
  if(T_WILL_FAIL)
    set_tests_properties(cli_${name} PROPERTIES WILL_FAIL TRUE)
  endif()
endfunction()

# compare: the second model's ratio to the first at a grid speed; a speed outside a table is said.
file(WRITE ${cli_dir}/half.csv
  "D_mm,d_mm,s_mm,n_rpm,Q_tph,P_kW\n"
  "160,70,75,20,1,0.2\n"
  "160,70,75,70,3.5,0.7\n")
auger_cli_test(compare_ratio ARGS compare speed.csv=ref half.csv=half --geometry 160,70,75 --n 20,45,70
               PASS "45 +4\\.500 +0\\.2250 +2\\.250 \\(x0\\.50\\) 0\\.4500 \\(x2\\.00\\)")
auger_cli_test(compare_outside ARGS compare speed.csv half.csv --n 20,80 PASS "80 +outside the table")
auger_cli_test(compare_no_overlap ARGS compare gap.csv --geometry 160,70,75 WILL_FAIL)

# 45 rpm lies halfway: Q = 4.5 t/h, P = 0.225 kW.
auger_cli_test(predict_json ARGS predict --table speed.csv --D 160 --d 70 --s 75 --n 45 --json
               PASS "\"Q_tph\": 4\\.5,[^}]*\"P_kW\": 0\\.22(5|49999)")
auger_cli_test(predict_range ARGS predict --table speed.csv --D 160 --d 70 --s 75 --n 20:70:25
               PASS "70.0 +7.0000 +0.3500")
auger_cli_test(predict_outside ARGS predict --table speed.csv --D 160 --d 70 --s 75 --n 80 WILL_FAIL)
auger_cli_test(predict_outside_says_why ARGS predict --table speed.csv --D 160 --d 70 --s 75 --n 80
               PASS "outside the grid.*--clamp")
auger_cli_test(predict_clamp ARGS predict --table speed.csv --D 160 --d 70 --s 75 --n 80 --clamp
               PASS "7.0000 +0.3500 .*\\(clamped\\)")
# 45 rpm at 1000 kg/m3: plug flow 1000 pi/4 (0.16^2 - 0.07^2) 0.075 (45/60) = 3.2922 t/h, so eta_v
# = 4.5 / 3.2922 = 1.3669 +- 2 %; E = 0.225 / 4.5 = 0.05 kWh/t +- 4 %. Without a bulk density: null.
auger_cli_test(predict_efficiency ARGS predict --table dense.csv --D 160 --d 70 --s 75 --n 45 --json
               PASS "\"eta_v\": 1\\.3668[0-9]*,[^}]*\"eta_v_std\": 0\\.02733[0-9]*,[^}]*\"E_kWh_per_t\": 0\\.0(5|49999)[0-9]*,[^}]*\"E_std_kWh_per_t\": 0\\.00(2|19999)")
auger_cli_test(predict_efficiency_text ARGS predict --table dense.csv --D 160 --d 70 --s 75 --n 45
               PASS "1\\.367 \\+- 0\\.027 +0\\.0500 \\+- 0\\.0020")
auger_cli_test(predict_no_density ARGS predict --table speed.csv --D 160 --d 70 --s 75 --n 45 --json
               PASS "\"eta_v\": null")
auger_cli_test(table_gap ARGS table info gap.csv PASS "missing D_mm=200, d_mm=60, s_mm=100, n_rpm=50")
# table plot: one line per construction of the grid; a table without speeds is refused.
file(WRITE ${cli_dir}/two.csv
  "D_mm,d_mm,s_mm,n_rpm,Q_tph,P_kW\n"
  "150,60,100,20,1,0.1\n150,60,100,50,2,0.2\n200,60,100,20,3,0.3\n200,60,100,50,6,0.5\n")
file(WRITE ${cli_dir}/nospeed.csv "D_mm,d_mm,s_mm,Q_tph,P_kW\n150,60,100,1,0.1\n200,60,100,3,0.3\n")
auger_cli_test(table_plot ARGS table plot two.csv --png two.png PASS "plot: two.png \\(2 constructions\\)")
auger_cli_test(table_plot_no_speed ARGS table plot nospeed.csv --png nospeed.png PASS "nospeed.csv:1: missing column n_rpm")
add_test(NAME cli_table_roundtrip
         COMMAND ${CMAKE_COMMAND} -DAUGER=$<TARGET_FILE:auger> -DDIR=${cli_dir}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/table_roundtrip.cmake)
set_tests_properties(cli_table_roundtrip PROPERTIES LABELS cli)

# Bad input that once gave a cryptic message or was ignored (issue 18), and outputs that would
# replace inputs or foreign files.
auger_cli_test(predict_table_folder ARGS predict --table . --D 160 --d 70 --s 75 --n 45 PASS "is a folder, not a table file")
auger_cli_test(predict_unknown_axis ARGS predict --table speed.csv --D 160 --d 70 --s 75 --n 45 --axis fil=0.8
               PASS "--axis 'fil': speed.csv has no such axis")
if(TARGET auger_diagnosis)
  file(WRITE ${cli_dir}/rec18.csv "t_s,n_rpm,P_kW,Q_tph\n0,45,0.2,4.5\n")
  auger_cli_test(diagnose_json_onto_measured ARGS diagnose --table speed.csv --measured rec18.csv --json rec18.csv
                 PASS "--json 'rec18.csv' is the --measured file")
  auger_cli_test(diagnose_extended_onto_table ARGS diagnose --table speed.csv --measured rec18.csv --json out18.json
                 --extended ./speed.csv PASS "--extended './speed.csv' is the --table file")
endif()
if(TARGET auger_logger)
  file(WRITE ${cli_dir}/foreign18.sqlite "a file the bench did not write\n")
  auger_cli_test(logger_bench_foreign_db ARGS logger-bench --frames 10 --no-live --db foreign18.sqlite
                 PASS "foreign18.sqlite: exists and is not a logger-bench scratch database")
  file(WRITE ${cli_dir}/sample18/plant.toml "# edited by hand\n")
  auger_cli_test(sample_plant_keeps_edited ARGS sample-plant --out sample18
                 PASS "sample18/plant.toml: exists and differs from the sample")
endif()
# auger-dem run: a folder or an empty file is not the default case; absurd run values are refused.
if(TARGET auger-dem)
  file(WRITE ${cli_dir}/empty18.toml "")
  file(WRITE ${cli_dir}/dt18.toml "[run]\ndt_s = 1e-300\n")
  foreach(t folder empty dt threads)
    if(t STREQUAL "folder")
      set(args run ${cli_dir})
      set(pass "is a folder, not a scenario file")
    elseif(t STREQUAL "empty")
      set(args run ${cli_dir}/empty18.toml)
      set(pass "nothing to run")
    elseif(t STREQUAL "dt")
      set(args run ${cli_dir}/dt18.toml)
      set(pass "dt18.toml:2: \\[run\\]: dt_s must be 0 \\(automatic\\) or within")
    else()
      set(args run ${PROJECT_SOURCE_DIR}/dem_offline/scenarios/ref160.toml --threads 100000)
      set(pass "--threads: Value 100000 not in range 0 to 1024")
    endif()
    add_test(NAME cli_dem_run_refuses_${t} COMMAND auger-dem ${args})
    set_tests_properties(cli_dem_run_refuses_${t} PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "${pass}")
  endforeach()
endif()
# auger-dem check: every shipped scenario reads without a fault (a bad window or key in a file
# that takes an hour to run is found here, in a second); a bad one is named with its line and key.
if(TARGET auger-dem)
  file(GLOB_RECURSE shipped_scenarios ${PROJECT_SOURCE_DIR}/dem_offline/scenarios/*.toml)
  add_test(NAME cli_dem_check_shipped COMMAND auger-dem check ${shipped_scenarios})
  # The shipped calibrations read, with their scenarios and every parameter a key of them.
  file(GLOB shipped_calibrations ${PROJECT_SOURCE_DIR}/dem_offline/calibrations/*.toml)
  foreach(calib ${shipped_calibrations})
    get_filename_component(stem ${calib} NAME_WE)
    add_test(NAME cli_dem_calibration_reads_${stem} COMMAND auger-dem calibrate-conveyor --check ${calib})
    set_tests_properties(cli_dem_calibration_reads_${stem} PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION ": ok [(]")
  endforeach()
  file(WRITE ${cli_dir}/window19.toml
    "[case]\nkind = \"periodic_section\"\nD_mm = 160\nd_mm = 70\ns_mm = 75\nfill = 0.3\n"
    "[run]\nmin_warmup_s = 1.0\nmin_measure_s = 2.4\nmax_s = 3.4\n")
  add_test(NAME cli_dem_check_names_key COMMAND auger-dem check ${cli_dir}/window19.toml)
  set_tests_properties(cli_dem_check_names_key PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "window19.toml:10: \\[run\\] max_s : steady state: max_s = 3.4, must be above")
  set_tests_properties(cli_dem_check_shipped PROPERTIES LABELS cli)
  # The exit status says the kind of failure (dem_exit.hpp, --help): 2 a bad key in a scenario,
  # an absurd value or option; 5 a file that cannot be read. Checked by status, not message.
  file(WRITE ${cli_dir}/badkey.toml "[run]\nspeed_rpm = 30\nspeed = 4\n")
  foreach(t badkey_run badkey_check dt_limit bad_option missing)
    if(t STREQUAL "badkey_run")
      set(expect 2)
      set(args run ${cli_dir}/badkey.toml)
    elseif(t STREQUAL "badkey_check")
      set(expect 2)
      set(args check ${cli_dir}/badkey.toml)
    elseif(t STREQUAL "dt_limit")
      set(expect 2)
      set(args run ${cli_dir}/dt18.toml)
    elseif(t STREQUAL "bad_option")
      set(expect 2)
      set(args run ${cli_dir}/badkey.toml --threads 100000)
    else()
      set(expect 5)
      set(args check ${cli_dir}/no_such_scenario.toml)
    endif()
    string(REPLACE ";" "|" args "${args}")  # one -D value; the script splits it again
    add_test(NAME cli_dem_exit_${t}
             COMMAND ${CMAKE_COMMAND} -DEXPECT=${expect} -DPROGRAM=$<TARGET_FILE:auger-dem> -DARGS=${args}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/exit_status.cmake)
    set_tests_properties(cli_dem_exit_${t} PROPERTIES LABELS cli)
  endforeach()
endif()
