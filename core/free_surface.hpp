// Free-surface detection (docs/method.md section 4).
//
// A fluid particle is on the free surface when its all-phase number density is low AND its
// neighbourhood is lopsided: n_i < beta n0 and |c_i| > offset d, where
//   c_i = sum_j V_j W_ij (x_j - x_i) / n0
// is the kernel-weighted centroid offset (zero inside a full support, 0.19 d on the flat
// surface of a lattice). The second test stops interior particles that sit in a small gap from
// being set to p = 0. A particle with n_i < betaLow n0 is on the surface whatever its centroid
// (a splash droplet with a symmetric but nearly empty support). Third, a particle whose
// kernel moment matrix M_i = -sum_j V_j f_ij dx (x) dx has its smallest eigenvalue below
// lambdaMin times the full-lattice value is on the surface: where the particles are stretched
// anisotropically (the oscillating drop) n stays near n0 at the tips, but M loses half its
// support in the direction of the missing neighbours (docs/method.md section 4). With
// lambdaSinglePhaseOnly the third test is left out for a particle with a fluid neighbour of
// another phase: a compressed cluster caged in another phase is anisotropic without being cut.
#pragma once

#include <cstdint>
#include <span>

#include "core/particles.hpp"
#include "core/support_list.hpp"

namespace fipsph {

struct FreeSurfaceParams {
  double n0 = 1.0;       // reference number density [-]
  double d = 1.0;        // particle spacing [m]
  double beta = 0.97;    // [-]
  double offset = 0.2;   // centroid offset threshold / d [-]
  double betaLow = 0.75; // [-]
  double lambdaMin = 0.55;      // [-] of the lattice value lambdaLattice
  double lambdaLattice = 1.0;   // smallest eigenvalue of M on the full lattice (= raw gradient factor)
  bool lambdaSinglePhaseOnly = false;  // the eigenvalue test only where the support holds one fluid phase
};

// Sets surface[i] = 1 for free-surface fluid particles, 0 otherwise (walls and dummies: 0).
// Returns the number of surface particles.
std::int64_t detectFreeSurface(const Particles& particles, const SupportList& pairs,
                               std::span<const double> n, const FreeSurfaceParams& params,
                               std::span<std::uint8_t> surface);

}  // namespace fipsph
