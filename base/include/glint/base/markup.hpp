// Escaping for the XML and HTML that glint's reports write (the bake
// report's SVG, the scene build's report.html): one function, safe in text
// and in quoted attribute values of both.
#pragma once

#include <string>
#include <string_view>

namespace glint {

// &, <, >, " and ' as character references; everything else unchanged.
inline std::string markup_escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  return out;
}

}  // namespace glint
