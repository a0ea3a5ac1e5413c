// The leading edge of a fluid: the largest x of one of its particles that is not scattered
// (app/scattered.hpp: its same-phase neighbours, walls included, fill at least a fifth of a
// lattice support; a lone particle or a pair of a splash do not count, three in a row do).
// With a lighter fluid around it, the total n of a splash droplet is that of the air it flies
// in; only the same-phase part says it is detached.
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
