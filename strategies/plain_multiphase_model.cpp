#include "strategies/plain_multiphase_model.hpp"

#include <fmt/format.h>
#include <stdexcept>

namespace fipsph {

void requireSeveralPhases(const Scene& scene, std::string_view model) {
  if (scene.fluids.size() < 2)
    throw std::invalid_argument(fmt::format(
        "interface.model = {}: the scene has {} fluid ('{}'); a multiphase treatment needs at "
        "least two (use single_phase for one)",
        model, scene.fluids.size(), scene.fluids.empty() ? "" : scene.fluids.front().name));
}

PlainMultiphaseModel::PlainMultiphaseModel(const ParamList& options) {
  for (const ParamEntry& e : options.entries) {
    if (e.key == "source") {
      crossPhaseSource_ = parseCrossPhaseSource(e, "plain_multiphase");
      continue;
    }
    if (e.key != "interface_coefficient")
      throw std::invalid_argument(fmt::format(
          "interface.options.{}: unknown option of interface.model = plain_multiphase; allowed: "
          "interface_coefficient, source",
          e.key));
    const auto* v = std::get_if<std::string>(&e.value.value);
    if (!v || (*v != "harmonic" && *v != "interface_aware"))
      throw std::invalid_argument(
          "interface.options.interface_coefficient: must be harmonic or interface_aware");
    interfaceAware_ = *v == "interface_aware";
  }
}

void PlainMultiphaseModel::checkScene(const Scene& scene) const {
  requireSeveralPhases(scene, name());
}

}  // namespace fipsph
