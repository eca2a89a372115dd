# auger::web: the plant page (logger/web/, built into the binary), its JSON API and live stream,
# served by Boost.Beast over a logger database. Header-only Boost; nothing fetched at run time.
if(TARGET auger_logger)
  set(AUGER_WEB_FILES index.html app.js style.css)
  set(AUGER_WEB_SOURCES)
  foreach(f IN LISTS AUGER_WEB_FILES)
    list(APPEND AUGER_WEB_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/web/${f})
  endforeach()
  set(AUGER_WEB_ASSETS_CPP ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
  add_custom_command(
    OUTPUT ${AUGER_WEB_ASSETS_CPP}
    COMMAND ${CMAKE_COMMAND} -DOUT=${AUGER_WEB_ASSETS_CPP} -DSRC_DIR=${CMAKE_CURRENT_SOURCE_DIR}/web
            "-DFILES=${AUGER_WEB_FILES}" -P ${PROJECT_SOURCE_DIR}/cmake/embed_web_assets.cmake
    DEPENDS ${AUGER_WEB_SOURCES} ${PROJECT_SOURCE_DIR}/cmake/embed_web_assets.cmake
    COMMENT "Embedding the plant page (logger/web/)"
    VERBATIM)

  add_library(auger_web
    src/web/downsample.cpp
    src/web/request.cpp
    src/web/plant_data.cpp
    src/web/server.cpp
    src/web/web_bench.cpp
    ${AUGER_WEB_ASSETS_CPP}
  )
  add_library(auger::web ALIAS auger_web)
  target_include_directories(auger_web PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
  target_link_libraries(auger_web
    PUBLIC auger::logger
    PRIVATE SQLite::SQLite3 Boost::headers nlohmann_json::nlohmann_json Threads::Threads)
  auger_set_warnings(auger_web)
endif()
