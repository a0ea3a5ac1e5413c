#include "app/run/diagnostics_table.hpp"

#include <algorithm>
#include <cmath>

#include "core/state_view.hpp"

namespace fipsph {

double densityMismatch(const Scene& scene, const IsphStepper& stepper, std::vector<double>& rhoAvg) {
  double mismatch = 0.0;
  if (scene.fluids.size() < 2) return mismatch;
  const Particles& P = stepper.particles();
  rhoAvg.resize(static_cast<std::size_t>(P.size()));
  stepper.model().smoothedDensity(stepper.context(), rhoAvg);
  const StateView state(stepper);
  for (Index i = 0; i < state.owned; ++i)
    if (P.kind[i] == Kind::Fluid)
      mismatch = std::max(mismatch, std::abs(rhoAvg[i] / (P.rho[i] * stepper.numberDensity()[i]) - 1.0));
  return state.max(mismatch);
}

}  // namespace fipsph
