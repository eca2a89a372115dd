# Warnings and sanitizers, applied per target through auger_set_warnings(<target>).
function(auger_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(AUGER_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

if(AUGER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
