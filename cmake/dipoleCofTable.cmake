# Reads NOAA's coefficient files (.COF: WMM2025, WMMHR2025) into the table the generated headers
# hold: include()d by scripts/gen_wmm_header.cmake and cmake/dipoleGenWmmhrHeader.cmake, not run
# on its own. It lives in cmake/ because a guest project (the Python module) has no scripts/.

# dipole_read_cof(<file> <max_degree> <epoch> <model> <prefix>)
#
# Checks the file's layout: a first line "<epoch> <model> <date>", one row "n m g h dg dh" for
# each n = 1..max_degree, m = 0..n in that order, then two lines of 9s; anything else stops with
# an error naming the line. The numbers are copied as text (each becomes a long double literal,
# ".0" added to an integer), so nothing is rounded. The rows are laid out as the IGRF table's: a
# g row for every (n, m) and an h row for m > 0, each with its value at the one epoch then its
# SV. Sets in the caller's scope:
#   <prefix>_rows                      the number of rows;
#   <prefix>_kinds, _degrees, _orders  the rows' 'g'/'h', n and m, each followed by ",", one
#                                      line per degree;
#   <prefix>_values                    "    <value>L, <sv>L,  // g n m" lines, one per row.
# Linear in the file's size (one loop over its lines, the output appended in blocks of one degree),
# so the 9044 rows of WMMHR2025 take about a second.
function(dipole_read_cof in max_degree epoch model prefix)
  file(STRINGS "${in}" _lines)
  list(LENGTH _lines _num_lines)
  math(EXPR _num_pairs "(${max_degree} + 1) * (${max_degree} + 2) / 2 - 1")
  math(EXPR _expect_lines "${_num_pairs} + 3")
  if(NOT _num_lines EQUAL _expect_lines)
    message(FATAL_ERROR "${in}: expected ${_expect_lines} lines (1 header + ${_num_pairs} rows + 2 end), found ${_num_lines}")
  endif()

  string(REPLACE "." "\\." _epoch_re "${epoch}")
  set(_num "-?[0-9]+\\.[0-9]+")
  set(_row_re "^[ \t]*([0-9]+)[ \t]+([0-9]+)[ \t]+(${_num})[ \t]+(${_num})[ \t]+(${_num})[ \t]+(${_num})[ \t]*$")
  math(EXPR _last_row "${_num_pairs} + 1")  # the line of the last row
  set(_kinds "")
  set(_degrees "")
  set(_orders "")
  set(_values "")
  set(_block "")
  set(_rows 0)
  set(_lineno 0)
  set(_n 1)
  set(_m 0)
  foreach(_line IN LISTS _lines)
    math(EXPR _lineno "${_lineno} + 1")
    if(_lineno EQUAL 1)
      if(NOT _line MATCHES "^[ \t]*${_epoch_re}[ \t]+${model}[ \t]+[0-9/]+[ \t]*$")
        message(FATAL_ERROR "${in}:1: expected '${epoch} ${model} <date>', got '${_line}'")
      endif()
      continue()
    endif()
    if(_lineno GREATER _last_row)
      if(NOT _line MATCHES "^9+$")
        message(FATAL_ERROR "${in}:${_lineno}: expected the end line of 9s, got '${_line}'")
      endif()
      continue()
    endif()
    if(NOT _line MATCHES "${_row_re}")
      message(FATAL_ERROR "${in}:${_lineno}: expected 'n m g h dg dh' (decimals), got '${_line}'")
    endif()
    if(NOT CMAKE_MATCH_1 EQUAL _n OR NOT CMAKE_MATCH_2 EQUAL _m)
      message(FATAL_ERROR "${in}:${_lineno}: row '${CMAKE_MATCH_1} ${CMAKE_MATCH_2}', expected '${_n} ${_m}'")
    endif()
    set(_g "${CMAKE_MATCH_3}")
    set(_h "${CMAKE_MATCH_4}")
    set(_dg "${CMAKE_MATCH_5}")
    set(_dh "${CMAKE_MATCH_6}")
    string(APPEND _block "    ${_g}L, ${_dg}L,  // g ${_n} ${_m}\n")
    string(APPEND _kinds "'g',")
    string(APPEND _degrees "${_n},")
    string(APPEND _orders "${_m},")
    math(EXPR _rows "${_rows} + 1")
    if(_m GREATER 0)
      string(APPEND _block "    ${_h}L, ${_dh}L,  // h ${_n} ${_m}\n")
      string(APPEND _kinds "'h',")
      string(APPEND _degrees "${_n},")
      string(APPEND _orders "${_m},")
      math(EXPR _rows "${_rows} + 1")
    elseif(NOT _h MATCHES "^-?0\\.0+$" OR NOT _dh MATCHES "^-?0\\.0+$")
      message(FATAL_ERROR "${in}:${_lineno}: h and dh/dt must be 0 for m = 0")
    endif()
    if(_m EQUAL _n)
      # One degree done: its rows join the values (the blocks keep the appends short) and the
      # index lists get a line break.
      string(APPEND _values "${_block}")
      set(_block "")
      string(APPEND _kinds "\n")
      string(APPEND _degrees "\n")
      string(APPEND _orders "\n")
      math(EXPR _n "${_n} + 1")
      set(_m 0)
    else()
      math(EXPR _m "${_m} + 1")
    endif()
  endforeach()

  set(${prefix}_rows "${_rows}" PARENT_SCOPE)
  set(${prefix}_kinds "${_kinds}" PARENT_SCOPE)
  set(${prefix}_degrees "${_degrees}" PARENT_SCOPE)
  set(${prefix}_orders "${_orders}" PARENT_SCOPE)
  set(${prefix}_values "${_values}" PARENT_SCOPE)
endfunction()

# dipole_cof_declarations(<name> <max_degree> <rows> <kinds> <degrees> <orders> <values> <out>)
#
# Sets <out> to the generated header's body, from "namespace dipole::detail {" to
# "// clang-format on": the arrays <name>_kind, _degree, _order and _values_nT of a one-epoch
# model (2025.0) and their sizes, filled with the given element lists (as dipole_read_cof
# returns them, or wrapped).
function(dipole_cof_declarations name max_degree rows kinds degrees orders values out)
  set(${out} "namespace dipole::detail {

/// Number of rows: g and h for n = 1..${max_degree}, m = 0..n (h only for m > 0).
inline constexpr int ${name}_num_rows = ${rows};
/// One model epoch, 2025.0; each row holds its value [nT] then its SV [nT/yr].
inline constexpr int ${name}_num_epochs = 1;
inline constexpr int ${name}_num_columns = 2;
inline constexpr int ${name}_epoch_year = 2025;
/// Highest degree in the table.
inline constexpr int ${name}_max_degree = ${max_degree};

/// 'g' or 'h' for each row.
inline constexpr char ${name}_kind[${name}_num_rows] = {
${kinds}};
/// Degree n of each row.
inline constexpr unsigned char ${name}_degree[${name}_num_rows] = {
${degrees}};
/// Order m of each row.
inline constexpr unsigned char ${name}_order[${name}_num_rows] = {
${orders}};

/// Row-major, two per row: the value at 2025.0 [nT], then the SV [nT/yr].
inline constexpr long double ${name}_values_nT[${name}_num_rows * ${name}_num_columns] = {
${values}};

}  // namespace dipole::detail
// clang-format on
" PARENT_SCOPE)
endfunction()
