// Text for XML and HTML attribute values and content: the five predefined entities replace
// & < > " ' (XML 1.0 sec. 4.6; HTML5 accepts them all). Used by the VTU/PVD writer and the
// case report.
#pragma once

#include <string>

namespace blunt {

inline std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
    case '&':
      out += "&amp;";
      break;
    case '<':
      out += "&lt;";
      break;
    case '>':
      out += "&gt;";
      break;
    case '"':
      out += "&quot;";
      break;
    case '\'':
      out += "&apos;";
      break;
    default:
      out += c;
    }
  }
  return out;
}

} // namespace blunt
