# cmake -DROOT=<dir> -P check_banned.cmake
# Fails when a C or C++ source under ROOT (src/, include/, port/, examples/) names an
# identifier that firmware must not use: the heap (malloc, calloc, realloc, free, new, delete),
# printing (printf and its family, puts), exceptions (throw, try, catch) or process exits
# (exit, abort). Comments and string literals are removed first, so prose may mention them.
if(NOT ROOT)
  message(FATAL_ERROR "check_banned.cmake: give -DROOT=<folder>")
endif()
file(GLOB_RECURSE files LIST_DIRECTORIES false
  ${ROOT}/src/*.c ${ROOT}/src/*.cpp ${ROOT}/src/*.h ${ROOT}/src/*.hpp
  ${ROOT}/include/*.h ${ROOT}/include/*.hpp
  ${ROOT}/port/*.c ${ROOT}/port/*.h ${ROOT}/examples/*.c ${ROOT}/examples/*.h)
if(NOT files)
  message(FATAL_ERROR "check_banned.cmake: no sources under ${ROOT}")
endif()
set(banned malloc calloc realloc free new delete printf fprintf sprintf snprintf vprintf
    vsnprintf puts throw try catch exit abort)
set(found 0)
foreach(f IN LISTS files)
  file(READ ${f} text)
  # Block comments, line comments, then string and character literals.
  string(REGEX REPLACE "/\\*([^*]|\\*+[^*/])*\\*+/" " " text "${text}")
  string(REGEX REPLACE "//[^\n]*" " " text "${text}")
  string(REGEX REPLACE "\"([^\"\\\\\n]|\\\\.)*\"" "\"\"" text "${text}")
  string(REGEX REPLACE "'([^'\\\\\n]|\\\\.)*'" "''" text "${text}")
  foreach(word IN LISTS banned)
    # Whole identifiers only: free_m or renewed do not count.
    if(text MATCHES "(^|[^A-Za-z0-9_])${word}([^A-Za-z0-9_]|$)")
      message(SEND_ERROR "${f}: uses banned identifier '${word}'")
      set(found 1)
    endif()
  endforeach()
endforeach()
list(LENGTH files n)
if(found)
  message(FATAL_ERROR "banned identifiers found")
endif()
message(STATUS "check_banned: ${n} files clean under ${ROOT}")
