#pragma once
// GP element sets from JSON: CelesTrak's (FORMAT=json: the OMM keywords as keys, numbers as
// JSON numbers) and Space-Track's (the same keys and more, every value a string); an array of
// objects or one object. Parsed with nlohmann/json's SAX interface (header-only, included by
// io/src/gp_json.cpp alone; the README's dependency note says why): RFC 8259 strict, every key
// seen (so duplicates are found), each number's text as written (so the same digits give the
// same double as in KVN). The fields go through the same conversion and checks as the KVN's
// (gp_fields.hpp).
//
// The rule for numbers: each record is either CelesTrak-typed (every numeric field a JSON
// number) or Space-Track-stringly (every numeric field a string holding a number); the first
// numeric field of the record sets which, and a record mixing the two is refused. A text field
// (OBJECT_NAME, OBJECT_ID, EPOCH, CLASSIFICATION_TYPE, the metadata) is a string in both; null
// is an absent value. Keys other than the OMM's are ignored (TLE_LINE1, DECAY_DATE, GP_ID, ...)
// if their values are not arrays or objects; a key twice in one object is refused.
#include <string>
#include <string_view>
#include <vector>

#include "dipole/io/gp_fields.hpp"

namespace dipole::io {

/// The element sets of a JSON text (CelesTrak's or Space-Track's; an array of objects or one
/// object), appended to `out`; `file` names the text in messages.
bool read_gp_json(std::string_view text, const std::string& file, std::vector<gp_record>& out,
                  std::string& why);

}  // namespace dipole::io
