# Warnings as errors on our own targets only; never global (docs/style.md, point 1).
set(DIPOLE_WARNINGS
  -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wdouble-promotion -Wshadow -Werror)

function(dipole_set_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE ${DIPOLE_WARNINGS})
  endif()
endfunction()
