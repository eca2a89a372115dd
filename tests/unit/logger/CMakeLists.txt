# Unit tests of the plant logger (auger::logger): one file per source file.
if(TARGET auger_logger)
  find_package(SQLite3 REQUIRED)
  find_package(Threads REQUIRED)
  find_package(ZLIB REQUIRED)  # the tests write BLF logs
  foreach(t frame candump asc blf log_formats dbc decoder store plant monitor replay can_source sample)
    set(may_skip "")
    if(t STREQUAL "can_source")
      set(may_skip MAY_SKIP)  # the vcan test needs a kernel with vcan
    elseif(t STREQUAL "log_formats")
      set(may_skip MAY_SKIP)  # the python-can test needs python3-can
    endif()
    auger_add_test(test_logger_${t}
      SOURCES test_${t}.cpp
      LIBS auger::logger SQLite::SQLite3 Threads::Threads ZLIB::ZLIB
      LABELS "unit;logger"
      TIMEOUT 120
      ${may_skip})
  endforeach()
endif()

# The plant page (auger::web): downsampling, request checks, the server on the loopback.
if(TARGET auger_web)
  find_package(Boost REQUIRED)
  find_package(nlohmann_json REQUIRED)
  foreach(t downsample request server)
    auger_add_test(test_logger_web_${t}
      SOURCES test_web_${t}.cpp
      LIBS auger::web SQLite::SQLite3 Boost::headers nlohmann_json::nlohmann_json Threads::Threads
      LABELS "unit;logger;web"
      TIMEOUT 120)
  endforeach()
endif()
