# auger::logger: plant data from the bus to the database (candump, python-can, Vector ASC and BLF
# logs, SocketCAN through Boost.Asio, DBC decoding, plant files, SQLite store, live monitor, replay).
find_package(SQLite3 REQUIRED)
find_package(Boost REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)  # BLF log containers

add_library(auger_logger
  src/can/frame.cpp
  src/can/candump.cpp
  src/can/asc.cpp
  src/can/blf.cpp
  src/can/log_formats.cpp
  src/can/dbc.cpp
  src/can/decoder.cpp
  src/store/store.cpp
  src/plant/plant.cpp
  src/plant/monitor.cpp
  src/plant/replay.cpp
  src/can/can_source.cpp
  src/plant/sample.cpp
  src/plant/bench.cpp
)
add_library(auger::logger ALIAS auger_logger)
target_include_directories(auger_logger PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(auger_logger
  PUBLIC auger::estimator
  PRIVATE SQLite::SQLite3 Boost::headers tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
          Threads::Threads ZLIB::ZLIB)
auger_set_warnings(auger_logger)

install(TARGETS auger_logger EXPORT augerTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/auger/logger DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/auger)
