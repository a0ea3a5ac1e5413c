// A small ordered tree of typed parameters: what the scene passes through, untouched, to a
// component that owns its own parameter names (the Belos and Ifpack2/MueLu lists of the
// solver block, the options of an interface model). solvers/ turns it into a
// Teuchos::ParameterList; nothing outside solvers/ sees Teuchos.
#pragma once

#include <string>
#include <variant>
#include <vector>

namespace fipsph {

struct ParamEntry;
struct ParamValue;

struct ParamList {
  std::vector<ParamEntry> entries;  // in file order
  [[nodiscard]] bool empty() const { return entries.empty(); }
  [[nodiscard]] const ParamEntry* find(const std::string& key) const;
  void set(const std::string& key, ParamValue value);
};

struct ParamValue {
  std::variant<bool, long long, double, std::string, ParamList> value;
};

struct ParamEntry {
  std::string key;
  ParamValue value;
  std::string location = {};  // where a scene file wrote it ("scene.yaml:12:5"), if known
};

inline const ParamEntry* ParamList::find(const std::string& key) const {
  for (const auto& e : entries)
    if (e.key == key) return &e;
  return nullptr;
}

inline void ParamList::set(const std::string& key, ParamValue value) {
  for (auto& e : entries)
    if (e.key == key) {
      e.value = std::move(value);
      return;
    }
  entries.push_back(ParamEntry{key, std::move(value)});
}

}  // namespace fipsph
