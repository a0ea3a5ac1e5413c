// Parts of docs/ generated from declarations in the code (scene fields, model options,
// references): a test fails when the page no longer holds what the code generates. Run the
// suite with FIPSPH_UPDATE_DOCS=1 to rewrite the generated parts in place (nothing else on the
// page changes), then review the diff.
#pragma once

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace fipsph::testing {

// The text between `begin` (a whole line) and `end` in `file`, or the reason it cannot be found.
struct GeneratedSection {
  bool found = false;
  std::string written;
  std::string problem;
};

inline std::string readWhole(const std::string& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Compares the section with `generated`; with FIPSPH_UPDATE_DOCS=1 rewrites it first. Returns
// "" when the page is up to date, else what is wrong.
inline std::string checkGeneratedSection(const std::string& file, const std::string& begin,
                                         const std::string& end, const std::string& generated) {
  std::string doc = readWhole(file);
  const std::string open = begin + "\n";
  const auto b = doc.find(open);
  if (b == std::string::npos) return file + " has no line " + begin;
  const auto e = doc.find(end, b + open.size());
  if (e == std::string::npos) return file + " has no " + end + " after " + begin;
  const std::string written = doc.substr(b + open.size(), e - b - open.size());
  if (written == generated) return "";
  const char* update = std::getenv("FIPSPH_UPDATE_DOCS");
  if (update != nullptr && std::string(update) == "1") {
    doc.replace(b + open.size(), e - b - open.size(), generated);
    std::ofstream(file) << doc;
    return "";
  }
  return file + ": the part after " + begin +
         " is out of date; run the tests with FIPSPH_UPDATE_DOCS=1 to regenerate it";
}

}  // namespace fipsph::testing
