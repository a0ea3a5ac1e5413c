// Initial particles from a scene: fluid on a square lattice of spacing d (carried by
// lattice.stream_function where the scene gives one) inside each fluid's region, then the tank
// walls (one PPE wall layer at d/2 outside each inner face, dummy layers behind it). Masses are
// m = rho d^2 (docs/method.md section 2).
#pragma once

#include "core/particles.hpp"
#include "core/scene/scene.hpp"

namespace fipsph {

// Throws std::invalid_argument naming the scene field when the geometry cannot be built
// (e.g. a tank whose width is not a whole number of d).
Particles generateParticles(const Scene& scene, double supportRadius);

// The bounding box [lo, hi] of the union of every fluid's region [m].
void fluidBounds(const Scene& scene, Point& lo, Point& hi);

// Largest distance of a fluid particle from `c` [m] (for the central-force time-step cap).
double maxFluidDistance(const Particles& particles, double cx, double cy);

}  // namespace fipsph
