// A minimal reader for the .vtu files VtuWriter writes, for the tests: parses the XML header
// and the raw appended block, and checks that the header's offsets and byte counts describe
// the block exactly.
#pragma once

#include <cstdint>
#include <cstring>
#include <map>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

namespace fipsph::io::test {

inline std::string xmlUnescape(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    const std::size_t semi = s.find(';', i);
    const std::string entity = s.substr(i, semi - i + 1);
    if (entity == "&amp;") out += '&';
    else if (entity == "&lt;") out += '<';
    else if (entity == "&gt;") out += '>';
    else if (entity == "&quot;") out += '"';
    else if (entity == "&apos;") out += '\'';
    else throw std::runtime_error("unknown XML entity " + entity);
    i = semi;
  }
  return out;
}

inline std::map<std::string, std::string> xmlAttributes(const std::string& tag) {
  std::map<std::string, std::string> attrs;
  static const std::regex re(R"re(([A-Za-z_]+)="([^"]*)")re");
  for (auto it = std::sregex_iterator(tag.begin(), tag.end(), re); it != std::sregex_iterator();
       ++it) {
    attrs[(*it)[1]] = xmlUnescape((*it)[2]);
  }
  return attrs;
}

struct VtuArray {
  std::string section;  // FieldData, PointData, Points, Cells
  std::map<std::string, std::string> attrs;
  std::string payload;  // raw bytes of an appended array; text of an ascii one
};

struct VtuFile {
  std::map<std::string, std::string> root;   // <VTKFile ...>
  std::map<std::string, std::string> piece;  // <Piece ...>
  std::vector<VtuArray> arrays;              // in header order
  std::string trailer;                       // text after the last block

  [[nodiscard]] const VtuArray& array(const std::string& section, const std::string& name) const {
    for (const auto& a : arrays) {
      if (a.section == section && a.attrs.count("Name") && a.attrs.at("Name") == name) return a;
    }
    throw std::runtime_error("no array " + section + "/" + name);
  }
};

inline std::size_t vtkTypeSize(const std::string& type) {
  if (type == "Float64" || type == "Int64" || type == "UInt64") return 8;
  if (type == "Int32" || type == "Float32" || type == "UInt32") return 4;
  if (type == "UInt8" || type == "Int8") return 1;
  throw std::runtime_error("unexpected VTK type " + type);
}

// Throws std::runtime_error describing the first inconsistency.
inline VtuFile parseVtu(const std::string& text) {
  VtuFile f;
  const std::string appendedTag = "<AppendedData encoding=\"raw\">";
  const std::size_t appended = text.find(appendedTag);
  if (appended == std::string::npos) throw std::runtime_error("no raw AppendedData");
  const std::size_t underscore = text.find('_', appended + appendedTag.size());
  if (underscore == std::string::npos) throw std::runtime_error("no '_' before the data");
  for (std::size_t i = appended + appendedTag.size(); i < underscore; ++i) {
    if (text[i] != ' ' && text[i] != '\n') throw std::runtime_error("junk before '_'");
  }
  const std::size_t base = underscore + 1;

  // Header tags.
  std::string section;
  std::size_t pos = 0;
  while (true) {
    const std::size_t open = text.find('<', pos);
    if (open == std::string::npos || open >= appended) break;
    const std::size_t close = text.find('>', open);
    const std::string tag = text.substr(open, close - open + 1);
    pos = close + 1;
    auto isTag = [&](const char* name) { return tag.rfind(std::string("<") + name, 0) == 0; };
    if (isTag("VTKFile")) {
      f.root = xmlAttributes(tag);
    } else if (isTag("Piece")) {
      f.piece = xmlAttributes(tag);
    } else if (isTag("FieldData") || isTag("PointData") || isTag("Points") || isTag("Cells")) {
      section = tag.substr(1, tag.find_first_of(" >") - 1);
    } else if (isTag("/FieldData") || isTag("/PointData") || isTag("/Points") || isTag("/Cells")) {
      section.clear();
    } else if (isTag("DataArray")) {
      VtuArray a{section, xmlAttributes(tag), {}};
      if (a.attrs.at("format") == "ascii") {
        const std::size_t end = text.find("</DataArray>", pos);
        a.payload = text.substr(pos, end - pos);
        pos = end + 12;
      } else if (a.attrs.at("format") != "appended") {
        throw std::runtime_error("unexpected format " + a.attrs.at("format"));
      }
      f.arrays.push_back(std::move(a));
    }
  }

  // Appended blocks: consecutive from offset 0, each a UInt64 byte count then the bytes.
  std::vector<VtuArray*> blocks;
  for (auto& a : f.arrays) {
    if (a.attrs.at("format") == "appended") blocks.push_back(&a);
  }
  const std::uint64_t points = std::stoull(f.piece.at("NumberOfPoints"));
  std::uint64_t expectedOffset = 0;
  for (VtuArray* a : blocks) {
    const std::uint64_t offset = std::stoull(a->attrs.at("offset"));
    if (offset != expectedOffset) {
      throw std::runtime_error("array " + a->attrs["Name"] + " at offset " + std::to_string(offset) +
                               ", the previous block ends at " + std::to_string(expectedOffset));
    }
    if (base + offset + 8 > text.size()) throw std::runtime_error("offset past the end");
    std::uint64_t bytes = 0;
    std::memcpy(&bytes, text.data() + base + offset, 8);
    const std::uint64_t components = std::stoull(a->attrs.at("NumberOfComponents"));
    if (bytes != points * components * vtkTypeSize(a->attrs.at("type"))) {
      throw std::runtime_error("array " + a->attrs["Name"] + " has " + std::to_string(bytes) +
                               " bytes, its header says otherwise");
    }
    if (base + offset + 8 + bytes > text.size()) throw std::runtime_error("block past the end");
    a->payload = text.substr(base + offset + 8, bytes);
    expectedOffset = offset + 8 + bytes;
  }
  f.trailer = text.substr(base + expectedOffset);
  return f;
}

template <class T>
std::vector<T> decode(const std::string& payload) {
  std::vector<T> v(payload.size() / sizeof(T));
  if (!v.empty()) std::memcpy(v.data(), payload.data(), v.size() * sizeof(T));  // data() may be null when empty
  return v;
}

}  // namespace fipsph::io::test
