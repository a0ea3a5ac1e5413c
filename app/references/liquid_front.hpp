// The leading edge of the densest fluid: the largest x of one of its particles that is not
// scattered (its same-phase kernel support, n over same-phase neighbours, walls included, is
// at least 0.3 n0, docs/output.md). With a lighter fluid around it, the total n of a splash
// droplet is that of the air it flies in; only the same-phase part says it is detached.
#pragma once

#include "core/scene/scene.hpp"
#include "core/state_view.hpp"

namespace fipsph {

// x [m] of the front of phase `phase` (-inf when it has no supported particle), over every
// rank.
double liquidFront(const StateView& state, std::uint8_t phase);

// The extent of the particle centres of fluid `phase` over every rank [m] (+-inf when it has
// none): the initial column whose faces the fronts measure from.
struct PhaseBox {
  double xmin, ymin, xmax, ymax;
};
PhaseBox phaseBox(const StateView& state, std::uint8_t phase);

}  // namespace fipsph
