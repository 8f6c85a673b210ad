# Helpers shared by the coefficient-table generators (gen_igrf_header.cmake,
# gen_wmm_header.cmake): include()d by them, not run on its own.

# Splits a line on runs of blanks into the list variable named by out.
function(_split line out)
  string(STRIP "${line}" _s)
  string(REGEX REPLACE "[ \t]+" ";" _s "${_s}")
  set(${out} "${_s}" PARENT_SCOPE)
endfunction()

# Wraps a ", "-separated list to lines of at most ~96 characters, indented by 4.
function(_wrap text out)
  string(REGEX REPLACE ", $" "," text "${text}")
  string(REPLACE ", " ",;" _items "${text}")
  set(_result "    ")
  set(_len 4)
  foreach(_it IN LISTS _items)
    string(LENGTH "${_it}" _l)
    math(EXPR _new "${_len} + ${_l} + 1")
    if(_new GREATER 96)
      string(APPEND _result "\n    ")
      set(_len 4)
    elseif(_len GREATER 4)
      string(APPEND _result " ")
      math(EXPR _len "${_len} + 1")
    endif()
    string(APPEND _result "${_it}")
    math(EXPR _len "${_len} + ${_l}")
  endforeach()
  set(${out} "${_result}\n" PARENT_SCOPE)
endfunction()
