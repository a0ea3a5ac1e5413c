#include "app/references/reference_phase.hpp"

#include <span>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace fipsph {

std::uint8_t densestPhase(const StateView& state) {
  const Particles& P = state.particles;
  std::uint8_t phase = 0;
  double rho = -1.0;
  for (Index i = 0; i < state.owned; ++i)
    if (P.kind[i] == Kind::Fluid && P.rho[i] > rho) {
      rho = P.rho[i];
      phase = P.phase[i];
    }
  if (state.distributed()) {
    // the densest over the ranks (the first rank's on a tie, as on one rank the first particle's)
    const double mine[2] = {rho, static_cast<double>(phase)};
    const std::span<const double> all = state.domain->allGather(mine);
    rho = -1.0;
    for (std::size_t r = 0; r < all.size(); r += 2)
      if (all[r] > rho) {
        rho = all[r];
        phase = static_cast<std::uint8_t>(all[r + 1]);
      }
  }
  return phase;
}

std::uint8_t referencePhase(const Scene& scene, const StateView& state, std::string_view reference) {
  const std::string& name = scene.reference.phase;
  if (name.empty()) return densestPhase(state);
  std::string names;
  for (std::size_t f = 0; f < scene.fluids.size(); ++f) {
    if (scene.fluids[f].name == name) return static_cast<std::uint8_t>(f);
    names += (f ? ", " : "") + scene.fluids[f].name;
  }
  throw std::invalid_argument(fmt::format(
      "reference.phase = '{}': no fluid of this scene has that name (reference.type = {} measures the "
      "fluid it names; the fluids: {})",
      name, reference, names));
}

}  // namespace fipsph
