// Particle number density n_i = sum_j V_j W_ij, self term included (FIP eq. 1), over every
// neighbour: fluid of any phase, wall and dummy. In multiphase runs this all-phase n is what
// detects the free surface, so a gas-liquid interface is not a free surface (docs/method.md section 4).
#pragma once

#include <span>

#include "core/kernel.hpp"
#include "core/particles.hpp"
#include "core/support_list.hpp"

namespace fipsph {

// Fills n for every particle that has a neighbour list (fluid and wall); dummies get V W(0).
void numberDensity(const Particles& particles, const SupportList& pairs, const Kernel& kernel,
                   std::span<double> n);

}  // namespace fipsph
