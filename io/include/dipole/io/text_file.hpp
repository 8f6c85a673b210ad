#pragma once
// A whole file read into memory for a reader that parses it in place (the GP, EOP, leap-second
// and coefficient readers): one place that tells "cannot open" from "read error", and that
// bounds what it keeps (a /dev/zero or an endless pipe given as an input is an error, not an
// exhausted memory).
#include <cstddef>
#include <cstdio>
#include <new>
#include <string>

namespace dipole::io {

/// The largest input read_text_file keeps: far above any catalogue, IERS table or model file
/// (CelesTrak's whole catalogue in XML is about 30 MB, WMMHR2025.COF 1 MB).
inline constexpr std::size_t max_text_file_bytes = std::size_t(1) << 30;

/// The bytes of `path` into `text`; false with `why` = "PATH: cannot open", "PATH: read error"
/// (a directory, an I/O error) or "PATH: larger than N bytes ..." (max_bytes) otherwise. stdio rather than
/// a stream: libstdc++'s stream iterators throw on a failed read, and the readers promise
/// one-line errors instead. Pipes and devices are read as files are (`--gp /dev/stdin`).
bool read_text_file(const std::string& path, std::string& text, std::string& why,
                    std::size_t max_bytes = max_text_file_bytes);

}  // namespace dipole::io
