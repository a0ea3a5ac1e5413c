// Interface treatments by name: one table (registry.cpp) with each treatment's name, one-line
// summary, declared options and constructor. The scene's `interface.model` (or --set
// interface.model=...) picks one; adding a treatment means one class and one line in the table.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/interface_model.hpp"
#include "strategies/model_options.hpp"

namespace fipsph {

struct TreatmentEntry {
  std::string name;
  std::string summary;                                      // one line, for --help and the docs
  const std::vector<ModelOption>& (*options)();             // its interface.options
  std::unique_ptr<InterfaceModel> (*make)(const ParamList& options);
};

// Every treatment, in the order help texts and default ablations list them.
const std::vector<TreatmentEntry>& treatments();

// Builds the treatment the scene names and checks the scene against it. Throws
// std::invalid_argument naming `interface.model` and the allowed names for an unknown name.
std::unique_ptr<InterfaceModel> makeInterfaceModel(const Scene& scene);

const std::vector<std::string>& interfaceModelNames();

// The model table of docs/scene-reference.md (name and summary), generated from treatments()
// (between the page's "generated: interface models" markers; test_model_options.cpp checks it).
std::string interfaceModelsMarkdown();

// The model-option table of docs/scene-reference.md, generated from the declarations (between
// the page's "generated: model options" markers; tests/unit/test_model_options.cpp checks it).
std::string modelOptionsMarkdown();

}  // namespace fipsph
