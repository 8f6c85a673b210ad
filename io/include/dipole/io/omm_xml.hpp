#pragma once
// GP element sets from a CCSDS OMM in XML (the NDM/XML schema, CCSDS 505.0-B-2, for the OMM of
// 502.0-B-3): one <omm>, or an <ndm> holding many, as CelesTrak serves them (FORMAT=xml).
// Parsed with pugixml (included by io/src/omm_xml.cpp alone; the README's dependency note says
// why); the fields go through the same conversion and checks as the KVN's (gp_fields.hpp). Refusals name the file, the line (from
// the parser's byte offsets), the object and the field.
#include <string>
#include <string_view>
#include <vector>

#include "dipole/io/gp_fields.hpp"

namespace dipole::io {

/// The element sets of an OMM XML text (a root <omm>, or a root <ndm> holding <omm>s), appended
/// to `out`; `file` names the text in messages.
bool read_omm_xml(std::string_view text, const std::string& file, std::vector<gp_record>& out,
                  std::string& why);

}  // namespace dipole::io
