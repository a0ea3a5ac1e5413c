#include "app/references/liquid_front.hpp"

#include <algorithm>
#include <limits>

#include "app/scattered.hpp"

namespace fipsph {

double liquidFront(const StateView& state, std::uint8_t phase) {
  const Particles& P = state.particles;
  const SupportList& pairs = state.pairs;
  const ScatteredTest scattered(state.kernel, state.lattice);
  const bool havePairs = pairs.offsets.size() == static_cast<std::size_t>(P.size()) + 1;
  double front = -std::numeric_limits<double>::infinity();
  for (Index i = 0; i < state.owned; ++i) {
    if (P.kind[i] != Kind::Fluid || P.phase[i] != phase || P.x[i] <= front) continue;
    if (havePairs && scattered(neighbourSupport(P, pairs, i).same)) continue;
    front = P.x[i];
  }
  return state.max(front);
}

PhaseBox phaseBox(const StateView& state, std::uint8_t phase) {
  const Particles& P = state.particles;
  const double inf = std::numeric_limits<double>::infinity();
  PhaseBox b{inf, inf, -inf, -inf};
  for (Index i = 0; i < state.owned; ++i)
    if (P.kind[i] == Kind::Fluid && P.phase[i] == phase) {
      b.xmin = std::min(b.xmin, P.x[i]);
      b.ymin = std::min(b.ymin, P.y[i]);
      b.xmax = std::max(b.xmax, P.x[i]);
      b.ymax = std::max(b.ymax, P.y[i]);
    }
  return {state.min(b.xmin), state.min(b.ymin), state.max(b.xmax), state.max(b.ymax)};
}

}  // namespace fipsph
