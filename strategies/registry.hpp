// Interface treatments by name. The scene's `interface.model` (or --set interface.model=...)
// picks one; adding a treatment means one class and one line in registry.cpp.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/interface_model.hpp"

namespace fipsph {

// Builds the treatment the scene names and checks the scene against it. Throws
// std::invalid_argument naming `interface.model` and the allowed names for an unknown name.
std::unique_ptr<InterfaceModel> makeInterfaceModel(const Scene& scene);

const std::vector<std::string>& interfaceModelNames();

}  // namespace fipsph
