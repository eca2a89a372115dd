# Runs a program and fails unless it exits with the status EXPECT (the statuses auger-dem
# documents in its --help: 2 bad input, 5 an I/O failure, ...), showing what it printed.
# cmake -DEXPECT=<status> -DPROGRAM=<path> -DARGS=<a|b|c> -P exit_status.cmake
string(REPLACE "|" ";" ARGS "${ARGS}")
execute_process(COMMAND ${PROGRAM} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc STREQUAL EXPECT)
  message(FATAL_ERROR "${PROGRAM} ${ARGS}: exit status ${rc}, expected ${EXPECT}\n${out}${err}")
endif()
message(STATUS "exit status ${rc}: ${err}")
