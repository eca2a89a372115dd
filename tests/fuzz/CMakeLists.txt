# Fuzz targets of the parsers of outside input: the logger's (candump, DBC, plant file), the
# measured-data CSV and the DEM scenario files. With any compiler each target runs as a unit test over
# its seed corpus and deterministic mutations; with clang it also builds as a libFuzzer binary
# (fuzz_candump, fuzz_dbc). tests/fuzz/run.sh builds and runs those briefly with clang++.
if(TARGET auger_logger)
  find_package(nlohmann_json REQUIRED)
  foreach(t candump dbc)
    auger_add_test(test_fuzz_${t}
      SOURCES fuzz_${t}.cpp fuzz_seed_test.cpp
      LIBS auger::logger
      LABELS "unit;fuzz"
      TIMEOUT 120)
    target_compile_definitions(test_fuzz_${t} PRIVATE AUGER_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t}")
    if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      # The parsers are compiled into the fuzzer itself, so that libFuzzer sees their coverage.
      set(src ${PROJECT_SOURCE_DIR}/logger/src/logger)
      add_executable(fuzz_${t} fuzz_${t}.cpp ${src}/frame.cpp ${src}/candump.cpp ${src}/dbc.cpp ${src}/decoder.cpp)
      target_include_directories(fuzz_${t} PRIVATE ${PROJECT_SOURCE_DIR}/logger/include)
      target_link_libraries(fuzz_${t} PRIVATE nlohmann_json::nlohmann_json)
      target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
      target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
      auger_set_warnings(fuzz_${t})
    endif()
  endforeach()
endif()

# The plant file, the measured CSV and the DEM scenario files: as unit tests over their corpus
# and mutations with any compiler (run.sh also builds plant and measured as libFuzzer binaries).
if(TARGET auger_logger)
  auger_add_test(test_fuzz_plant SOURCES fuzz_plant.cpp fuzz_seed_test.cpp LIBS auger::logger LABELS "unit;fuzz" TIMEOUT 120)
  target_compile_definitions(test_fuzz_plant PRIVATE AUGER_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus/plant")
endif()
if(TARGET auger_diagnosis)
  auger_add_test(test_fuzz_measured SOURCES fuzz_measured.cpp fuzz_seed_test.cpp LIBS auger::diagnosis LABELS "unit;fuzz" TIMEOUT 120)
  target_compile_definitions(test_fuzz_measured PRIVATE AUGER_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus/measured")
endif()
if(TARGET auger_dem)
  auger_add_test(test_fuzz_scenario SOURCES fuzz_scenario.cpp fuzz_seed_test.cpp LIBS auger::dem LABELS "unit;fuzz" TIMEOUT 300)
  target_compile_definitions(test_fuzz_scenario PRIVATE AUGER_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus/scenario")
endif()
