// Text for XML and HTML element content and attribute values (either quote kind): &, <, >, "
// and ' as entities. The one escape of every writer of .vtu, SVG and HTML.
#pragma once

#include <string>
#include <string_view>

namespace hexproof::io {

inline std::string xml_escape(std::string_view s) {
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
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace hexproof::io
