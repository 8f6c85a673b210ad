#pragma once
// A whole file read into memory for a reader that parses it in place (the GP, EOP, leap-second
// and coefficient readers): one place that tells "cannot open" from "read error".
#include <cstdio>
#include <string>

namespace dipole::io {

/// The bytes of `path` into `text`; false with `why` = "PATH: cannot open" or "PATH: read
/// error" (a directory, an I/O error) otherwise. stdio rather than a stream: libstdc++'s
/// stream iterators throw on a failed read, and the readers promise one-line errors instead.
inline bool read_text_file(const std::string& path, std::string& text, std::string& why) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) {
    why = path + ": cannot open";
    return false;
  }
  text.clear();
  char buffer[65536];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) text.append(buffer, n);
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) {
    why = path + ": read error";
    return false;
  }
  return true;
}

}  // namespace dipole::io
