// Escaping text for XML attribute values (array names, file names in the VTK files).
#pragma once

#include <string_view>

#include <fmt/format.h>

namespace fipsph::io {

// Appends `text` with & < > " ' replaced by entities.
inline void appendXmlEscaped(fmt::memory_buffer& out, std::string_view text) {
  for (const char c : text) {
    switch (c) {
      case '&': out.append(std::string_view("&amp;")); break;
      case '<': out.append(std::string_view("&lt;")); break;
      case '>': out.append(std::string_view("&gt;")); break;
      case '"': out.append(std::string_view("&quot;")); break;
      case '\'': out.append(std::string_view("&apos;")); break;
      default: out.push_back(c);
    }
  }
}

}  // namespace fipsph::io
