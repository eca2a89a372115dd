# Two targets live here: auger::logger (bus to database) and auger::diagnosis (fits effects to
# measured data). Each has its own file.
include(${CMAKE_CURRENT_SOURCE_DIR}/logger_targets.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/diagnosis_targets.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/web_targets.cmake OPTIONAL)
