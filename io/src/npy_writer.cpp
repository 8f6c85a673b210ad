// The definitions of npy_writer.hpp's functions, compiled once into dipole::io.
#include "dipole/io/npy_writer.hpp"

namespace dipole::io {

std::vector<npy_field> npy_fields_of_csv_header(const std::string& header) {
  std::vector<npy_field> fields;
  const std::size_t size =
      !header.empty() && header.back() == '\n' ? header.size() - 1 : header.size();
  for (std::size_t at = 0; at <= size;) {
    const std::size_t end = std::min(header.find(',', at), size);
    fields.push_back({header.substr(at, end - at), npy_type::float64});
    at = end + 1;
  }
  return fields;
}

std::string npy_header(const std::vector<npy_field>& fields, std::uint64_t rows) {
  std::string dict = "{'descr': [";
  for (std::size_t k = 0; k < fields.size(); ++k) {
    if (k) dict += ", ";
    dict += "('" + fields[k].name + "', '" + npy_descr(fields[k].type) + "')";
  }
  const std::string count = std::to_string(rows);
  dict += "], 'fortran_order': False, 'shape': (" + count + ",), }";
  dict.append(npy_count_digits - count.size(), ' ');
  const std::size_t prefix = 10;  // magic (6), version (2), header length (2)
  const std::size_t unpadded = prefix + dict.size() + 1;
  dict.append((npy_alignment - unpadded % npy_alignment) % npy_alignment, ' ');
  dict += '\n';
  const std::size_t len = dict.size();
  std::string out = "\x93NUMPY";
  out += char(1);
  out += char(0);
  out += char(len & 0xFF);
  out += char((len >> 8) & 0xFF);
  return out + dict;
}

bool npy_check_fields(const std::vector<npy_field>& fields, std::string& error) {
  if (fields.empty()) {
    error = "an .npy record needs at least one field";
    return false;
  }
  for (std::size_t k = 0; k < fields.size(); ++k) {
    const std::string& name = fields[k].name;
    bool printable = !name.empty();
    for (const char c : name)
      printable = printable && c >= ' ' && c <= '~' && c != '\'' && c != '\\';
    if (!printable) {
      error = "field name '" + name +
              "': allowed: non-empty printable ASCII without quote or backslash";
      return false;
    }
    for (std::size_t j = 0; j < k; ++j)
      if (fields[j].name == name) {
        error = "field name '" + name + "' is given twice; allowed: unique names";
        return false;
      }
  }
  if (npy_header(fields, 0).size() - 10 > 0xFFFF) {
    error = "the .npy header of these fields is over 65535 bytes (the limit of version 1.0)";
    return false;
  }
  return true;
}

char* npy_put_float64(char* out, double v) noexcept {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return npy_put_uint64(out, bits);
}

}  // namespace dipole::io
