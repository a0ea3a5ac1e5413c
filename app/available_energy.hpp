// The energy a closed flow could ever release: E0 - E_min, E0 the initial kinetic plus potential
// energy and E_min the potential energy of the lowest arrangement of the same particles
// (docs/method.md section 16). A closed, unforced flow can only lose energy, so a run's
// energy rise is judged against this: the part of it that a physical flow could have turned
// into motion.
//
// E_min: the lattice positions (spacing d, the scene's lattice origin) inside the scene's
// tanks, ordered by the potential Phi = -g . x + 1/2 Omega^2 |x - c|^2, are filled with the
// particles from the heaviest down (the rearrangement that minimises sum m Phi over those
// positions: the fluid levelled and sorted by density). A scene without tanks uses the fluid's
// own initial positions (a free drop: its particles sorted by density towards the centre).
#pragma once

#include "core/body_force.hpp"
#include "core/particles.hpp"
#include "core/scene/scene.hpp"

namespace fipsph {

struct AvailableEnergy {
  double initial = 0.0;   // E0 = sum 1/2 m |u|^2 + m Phi [J/m]
  double minimal = 0.0;   // E_min [J/m], the same datum
  [[nodiscard]] double available() const { return initial - minimal; }
};

// Over the fluid particles of `particles` (the whole scene, before any decomposition).
[[nodiscard]] AvailableEnergy availableEnergy(const Scene& scene, const Particles& particles, const BodyForce& force);

}  // namespace fipsph
