// The definitions of text_file.hpp's functions, compiled once into dipole::io.
#include "dipole/io/text_file.hpp"

namespace dipole::io {

bool read_text_file(const std::string& path, std::string& text, std::string& why,
                    std::size_t max_bytes) {
  if (path.find('\0') != std::string::npos) {  // c_str() would name another file
    why = "a path with a NUL byte; allowed: a file path";
    return false;
  }
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) {
    why = path + ": cannot open";
    return false;
  }
  text.clear();
  bool too_large = false;
  try {
    char buffer[65536];
    for (std::size_t n; !too_large && (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) {
      too_large = n > max_bytes - text.size();
      if (!too_large) text.append(buffer, n);
    }
  } catch (const std::bad_alloc&) {
    too_large = true;
  }
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (too_large) {
    text.clear();
    text.shrink_to_fit();
    why = path + ": larger than " + std::to_string(max_bytes) +
          " bytes; allowed: a text file of at most that";
    return false;
  }
  if (failed) {
    why = path + ": read error";
    return false;
  }
  return true;
}

}  // namespace dipole::io
