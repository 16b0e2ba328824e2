# Warnings and sanitizers are set per target, never through global flags, so nothing leaks
# into a parent project.
function(flightpath_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(FLIGHTPATH_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(FLIGHTPATH_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all
      -fno-omit-frame-pointer)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
  endif()
endfunction()
