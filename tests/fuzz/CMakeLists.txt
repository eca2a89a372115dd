# Fuzz targets of the parsers of outside input: the logger's (candump, ASC, BLF, DBC, plant file), the
# measured-data CSV, the DEM scenario files, the .augtab table and the DEM checkpoint. With any
# compiler each target runs as a unit test over its seed corpus and deterministic mutations; with
# clang it also builds as a libFuzzer binary (fuzz_candump, fuzz_dbc, fuzz_asc, fuzz_blf, fuzz_augtab).
# tests/fuzz/run.sh builds and runs those (and measured, checkpoint) briefly with clang++.
if(TARGET auger_logger)
  find_package(nlohmann_json REQUIRED)
  find_package(ZLIB REQUIRED)
  foreach(t candump dbc asc blf)
    auger_add_test(test_fuzz_${t}
      SOURCES fuzz_${t}.cpp fuzz_seed_test.cpp
      LIBS auger::logger ZLIB::ZLIB
      LABELS "unit;fuzz"
      TIMEOUT 120)
    target_compile_definitions(test_fuzz_${t} PRIVATE AUGER_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t}")
    if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      # The parsers are compiled into the fuzzer itself, so that libFuzzer sees their coverage.
      set(src ${PROJECT_SOURCE_DIR}/logger/src/can)
      add_executable(fuzz_${t} fuzz_${t}.cpp ${src}/frame.cpp ${src}/candump.cpp ${src}/dbc.cpp ${src}/decoder.cpp
                     ${src}/asc.cpp ${src}/blf.cpp)
      target_include_directories(fuzz_${t} PRIVATE ${PROJECT_SOURCE_DIR}/logger/include)
      target_link_libraries(fuzz_${t} PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB)
      target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
      target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
      auger_set_warnings(fuzz_${t})
    endif()
  endforeach()
endif()

# The .augtab readers (a controller's view and the owning loader): a unit test with any compiler;
# with clang also a libFuzzer binary, the estimator's sources compiled in for their coverage.
auger_add_test(test_fuzz_augtab SOURCES fuzz_augtab.cpp fuzz_seed_test.cpp LIBS auger::estimator LABELS "unit;fuzz" TIMEOUT 120)
target_compile_definitions(test_fuzz_augtab PRIVATE AUGER_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus/augtab")
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  get_target_property(core_sources auger_estimator_core SOURCES)
  list(TRANSFORM core_sources PREPEND ${PROJECT_SOURCE_DIR}/estimator/)
  add_executable(fuzz_augtab fuzz_augtab.cpp ${core_sources} ${PROJECT_SOURCE_DIR}/estimator/host/src/table.cpp)
  target_include_directories(fuzz_augtab PRIVATE ${PROJECT_SOURCE_DIR}/estimator/core/include
                             ${PROJECT_SOURCE_DIR}/estimator/host/include)
  target_compile_definitions(fuzz_augtab PRIVATE AUGER_MAX_AXES=${AUGER_MAX_AXES})
  target_compile_options(fuzz_augtab PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_augtab PRIVATE -fsanitize=fuzzer,address,undefined)
  auger_set_warnings(fuzz_augtab)
endif()

# The plant file, the measured CSV and the DEM scenario files: as unit tests over their corpus
# and mutations with any compiler (run.sh also builds plant and measured as libFuzzer binaries).
if(TARGET auger_logger)
  auger_add_test(test_fuzz_plant SOURCES fuzz_plant.cpp fuzz_seed_test.cpp LIBS auger::logger LABELS "unit;fuzz" TIMEOUT 120)
  target_compile_definitions(test_fuzz_plant PRIVATE AUGER_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus/plant"
    AUGER_FUZZ_MIN_ACCEPTED_PERMILLE=5)
endif()
if(TARGET auger_diagnosis)
  auger_add_test(test_fuzz_measured SOURCES fuzz_measured.cpp fuzz_seed_test.cpp LIBS auger::diagnosis LABELS "unit;fuzz" TIMEOUT 120)
  target_compile_definitions(test_fuzz_measured PRIVATE AUGER_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus/measured"
    AUGER_FUZZ_MIN_ACCEPTED_PERMILLE=5)
endif()
if(TARGET auger_dem)
  auger_add_test(test_fuzz_scenario SOURCES fuzz_scenario.cpp fuzz_seed_test.cpp LIBS auger::dem LABELS "unit;fuzz" TIMEOUT 300)
  target_compile_definitions(test_fuzz_scenario PRIVATE AUGER_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus/scenario")
endif()
# The DEM checkpoint reader, restoring into the set-ups in setup/ that wrote the seeds; it reads
# their scenario files through the private readers, hence dem_offline/src and toml++.
if(TARGET auger_dem)
  find_package(tomlplusplus REQUIRED)
  auger_add_test(test_fuzz_checkpoint SOURCES fuzz_checkpoint.cpp fuzz_seed_test.cpp
    LIBS auger::dem tomlplusplus::tomlplusplus LABELS "unit;fuzz" TIMEOUT 300)
  target_include_directories(test_fuzz_checkpoint PRIVATE ${PROJECT_SOURCE_DIR}/dem_offline/src)
  target_compile_definitions(test_fuzz_checkpoint PRIVATE AUGER_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus/checkpoint"
    AUGER_FUZZ_SETUP_DIR="${CMAKE_CURRENT_SOURCE_DIR}/setup" AUGER_FUZZ_MIN_ACCEPTED_PERMILLE=5)
endif()
