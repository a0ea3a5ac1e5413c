// The options a treatment reads from `interface.options`, declared once: key, allowed values
// (or "a number > 0"), default and a one-line doc. ModelOptions checks a scene's options
// against the declaration (unknown key, wrong type, value not allowed, each message naming the
// field, the value, what is allowed and where in the scene file it was written), and the
// model-option table of docs/scene-reference.md is generated from the same declarations
// (strategies/registry.hpp, modelOptionsMarkdown; a unit test fails when the page is stale).
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "solvers/param_tree.hpp"

namespace fipsph {

struct ModelOption {
  std::string key;
  std::vector<std::string> choices;  // allowed words; empty: a finite number > 0
  std::string defaultValue;          // as a scene writes it, or a phrase when it depends
  std::string doc;                   // one line: what the choices mean
  // earlier names of choices, still read with a deprecation note on stderr: {old, new}
  std::vector<std::pair<std::string, std::string>> renamed = {};
};

class ModelOptions {
 public:
  // Throws std::invalid_argument for a key the model does not declare.
  ModelOptions(std::string_view model, const std::vector<ModelOption>& declared, const ParamList& given);

  [[nodiscard]] bool given(const std::string& key) const { return options_.find(key) != nullptr; }
  // The given word (a renamed one mapped to its new name), else `fallback`; throws for a value
  // the declaration does not allow.
  [[nodiscard]] std::string choice(const std::string& key, const std::string& fallback) const;
  // The same with the declared default (one of its choices), so that the default is written
  // once, in the declaration.
  [[nodiscard]] std::string choice(const std::string& key) const;
  // The given number, else `fallback`; throws unless finite and > 0.
  [[nodiscard]] double positive(const std::string& key, double fallback) const;
  // The same with the declared default (a number as the scene writes it).
  [[nodiscard]] double positive(const std::string& key) const;

 private:
  [[nodiscard]] const ModelOption& declaration(const std::string& key) const;
  [[nodiscard]] std::string where(const std::string& key) const;
  std::string model_;
  const std::vector<ModelOption>& declared_;
  const ParamList& options_;
};

}  // namespace fipsph
