# DEM validation against analytic results and conservation laws (short versions, seconds each).
if(TARGET auger_dem)
  auger_add_test(dem_validation_impact SOURCES test_impact.cpp LIBS auger::dem LABELS "validation" TIMEOUT 300)
  auger_add_test(dem_validation_flow SOURCES test_flow_measures.cpp LIBS auger::dem LABELS "validation" TIMEOUT 300)
  auger_add_test(dem_validation_mesh SOURCES test_mesh_contact.cpp LIBS auger::dem LABELS "validation" TIMEOUT 600)
  auger_add_test(dem_validation_rolling_cohesion SOURCES test_rolling_cohesion.cpp LIBS auger::dem LABELS "validation" TIMEOUT 300)
  # Heaps of 1000 spheres (about a minute). The long case, 6000 spheres (a minute more), has its own
  # entry labelled long, which CI leaves out (ctest -LE long) and `ctest -L long` runs.
  auger_add_test(dem_validation_heap SOURCES test_heap.cpp LIBS auger::dem LABELS "validation" TIMEOUT 900 MAY_SKIP)
  add_test(NAME dem_validation_heap_long COMMAND dem_validation_heap --test-suite=may_skip)
  set_tests_properties(dem_validation_heap_long PROPERTIES LABELS "validation;long" TIMEOUT 3600
                       ENVIRONMENT AUGER_DEM_LONG=1 SKIP_RETURN_CODE 77)
  # Container fill and a 3-run heap search on 250 spheres (~15 s).
  auger_add_test(dem_validation_calibrate SOURCES test_calibrate.cpp LIBS auger::dem LABELS "validation" TIMEOUT 300)
endif()
# auger-dem names its version and the source revision it was built from: what a sweep writes
# into a table's engine_version.
if(TARGET auger-dem)
  add_test(NAME dem_cli_version COMMAND auger-dem --version)
  set_tests_properties(dem_cli_version PROPERTIES LABELS "unit"
    PASS_REGULAR_EXPRESSION "^auger-dem [0-9]+[.][0-9]+[.][0-9]+ [(](git [0-9a-f]+(-dirty)?|source revision unknown)[)]")
endif()
# auger-dem calibrate refuses bad options before any run, naming the option.
if(TARGET auger-dem)
  foreach(bad "--seeds;0" "--budget;1;--seeds;2" "--rolling-max;-1" "--floor;steel" "--angle-deg;95")
    list(GET bad 0 opt)
    string(REPLACE "-" "" id "${opt}")
    add_test(NAME dem_cli_calibrate_bad_${id} COMMAND auger-dem calibrate ${bad})
    set_tests_properties(dem_cli_calibrate_bad_${id} PROPERTIES LABELS "unit" PASS_REGULAR_EXPRESSION "auger-dem: ${opt}")
  endforeach()
endif()
# auger-dem calibrate-conveyor: three real runs of a small section, journaled, then resumed
# without running again (about 10 s).
if(TARGET auger-dem)
  add_test(NAME dem_calibrate_conveyor
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/calibrate_conveyor.sh $<TARGET_FILE:auger-dem> ${CMAKE_CURRENT_BINARY_DIR}/calibrate_conveyor)
  set_tests_properties(dem_calibrate_conveyor PROPERTIES LABELS "validation" TIMEOUT 600)
endif()
# auger-dem run refuses a half-given speed schedule, naming the file, the line and the key.
if(TARGET auger-dem)
  set(sched_dir ${CMAKE_CURRENT_BINARY_DIR}/schedule_bad)
  file(MAKE_DIRECTORY ${sched_dir})
  file(WRITE ${sched_dir}/no_step.toml "[case]\nkind = \"hopper_conveyor\"\nD_mm = 80\nd_mm = 30\ns_mm = 60\nschedule_rpm = [40, 60]\n")
  file(WRITE ${sched_dir}/bad_step.toml "[case]\nkind = \"hopper_conveyor\"\nD_mm = 80\nd_mm = 30\ns_mm = 60\nschedule_rpm = [40]\nschedule_step_s = -1\n")
  add_test(NAME dem_cli_schedule_no_step COMMAND auger-dem run ${sched_dir}/no_step.toml)
  set_tests_properties(dem_cli_schedule_no_step PROPERTIES LABELS "unit"
    PASS_REGULAR_EXPRESSION "no_step.toml:6: .*schedule_rpm.*together")
  add_test(NAME dem_cli_schedule_bad_step COMMAND auger-dem run ${sched_dir}/bad_step.toml)
  set_tests_properties(dem_cli_schedule_bad_step PROPERTIES LABELS "unit"
    PASS_REGULAR_EXPRESSION "bad_step.toml:7: .*schedule_step_s")
endif()
# The shipped DEM tables against the trends of the paper's Figs. 12-13.
auger_add_test(shipped_tables SOURCES test_shipped_tables.cpp LIBS auger::estimator LABELS "validation")
# auger-dem against LIGGGHTS 3.8 on a small turning screw (seconds); skipped without LIGGGHTS.
if(TARGET auger-dem)
  add_test(NAME dem_crosscheck_small
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/crosscheck_small.sh $<TARGET_FILE:auger-dem> ${CMAKE_CURRENT_BINARY_DIR}/crosscheck_small)
  set_tests_properties(dem_crosscheck_small PROPERTIES LABELS "validation;crosscheck" SKIP_RETURN_CODE 77 TIMEOUT 600)
  # REF-160 against LIGGGHTS 3.8's figure for it (about 10 CPU minutes: ctest -L long).
  add_test(NAME dem_reference_figure_ref160
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/reference_figure.sh $<TARGET_FILE:auger-dem> ${CMAKE_CURRENT_BINARY_DIR}/reference_figure)
  set_tests_properties(dem_reference_figure_ref160 PROPERTIES LABELS "validation;long" TIMEOUT 3600)
  # SIGTERM: the checkpoint is written and the restart goes on bit for bit (seconds).
  add_test(NAME dem_stop_restart
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stop_restart.sh $<TARGET_FILE:auger-dem> ${CMAKE_CURRENT_BINARY_DIR}/stop_restart)
  set_tests_properties(dem_stop_restart PROPERTIES LABELS "validation" TIMEOUT 600)
  # LIGGGHTS stopped by SIGTERM and resumed from its forced restart (scripts/liggghts-resume.sh):
  # the series complete, and equal to a straight run's in its statistics; skipped without it.
  add_test(NAME dem_liggghts_resume
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/liggghts_resume.sh $<TARGET_FILE:auger-dem> ${CMAKE_CURRENT_BINARY_DIR}/liggghts_resume)
  set_tests_properties(dem_liggghts_resume PROPERTIES LABELS "validation;crosscheck" SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()
# LIGGGHTS 3.8 against the analytic force of a sphere on a convex faceted edge (its per-facet
# contact rule, which auger-dem's [case] mesh_contacts = "per_facet" reproduces); skipped without it.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME dem_crosscheck_facet_ridge
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/facet_ridge.py ${CMAKE_CURRENT_BINARY_DIR}/facet_ridge)
  set_tests_properties(dem_crosscheck_facet_ridge PROPERTIES LABELS "validation;crosscheck" SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()
