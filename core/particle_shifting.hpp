// Fickian particle shifting (Lind, Xu, Stansby & Rogers 2012; coefficient after Skillen et al.
// 2013): after the corrector each fluid particle moves down the gradient of the kernel sum,
//   dr_i = -A h |u_i| dt grad C_i,   grad C_i = sum_j V_j grad_i W_ij,
// so that clusters spread out, and its velocity is re-interpolated at the new position,
// u_i += (grad u)_i . dr_i (the corrected gradient, exact for a linear velocity field), so the
// particle moves within the flow rather than changing it. On the free surface the outward
// normal part of dr is dropped (there is nothing beyond the surface to balance it), next to
// another phase the part across the interface is dropped (shifting must not mix the fluids),
// and dr is capped at `maxShift` d. A scene turns it on with scheme.shifting; off, it costs nothing.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/particles.hpp"
#include "core/support_list.hpp"

namespace fipsph {

struct ShiftingParams {
  double coefficient = 2.0;  // A [-]
  double h = 0.0;            // smoothing length [m]
  double d = 0.0;            // particle spacing [m]
  double maxShift = 0.1;     // cap on |dr| / d per step [-]
  double minDet = 0.1;       // the velocity Taylor correction's degenerate-support threshold [-]
  Index owned = -1;          // the result maximises over the first `owned` particles (-1: all)
  bool nearSurface = false;  // drop the outward normal part next to the free surface too
};

class ParticleShifting {
 public:
  struct Result {
    double maxShift = 0.0;  // largest shift of the step [m]
    Index maxParticle = -1; // that particle (-1: none moved)
  };
  Result apply(const ShiftingParams& params, double dt, Particles& P, const SupportList& pairs,
               std::span<const std::uint8_t> surface);

  // The velocity re-interpolation the last apply gave particle i [m/s].
  [[nodiscard]] double velocityChangeX(Index i) const { return i < static_cast<Index>(cu_.size()) ? cu_[i] : 0.0; }
  [[nodiscard]] double velocityChangeY(Index i) const { return i < static_cast<Index>(cv_.size()) ? cv_[i] : 0.0; }

 private:
  std::vector<double> sx_, sy_, cu_, cv_;
};

}  // namespace fipsph
