// HS: the higher-order source (Khayyer, Gotoh & Shao 2009; docs/method.md section 6), the exact time
// derivative of the number density,
//   Dn_i/Dt = sum_j V_j W'(r_ij) (r_ij . u_ij) / r_ij,   r_ij = x_j - x_i, u_ij = u_j - u_i,
// which is the SPH form of -n0 div u up to the lattice factor c_S (LatticeConstants::cS).
//
// Walls and dummies enter with the velocity dt f(x) (the body-force increment of this step),
// not 0: the part of the wall flux that the body force causes is carried by the Neumann wall
// pressure (dummy pressure = hydrostatic), so the source keeps only the fluid's own motion
// relative to the wall. With fluid at rest this makes the source vanish identically, and the
// PPE then returns the hydrostatic pressure exactly (docs/method.md, "walls").
#pragma once

#include "core/body_force.hpp"
#include "core/particles.hpp"
#include "core/support_list.hpp"

namespace fipsph {

// The PPE source (docs/method.md, "source").
enum class SourceType {
  HS,                   // c_S/(n0 dt) Dn/Dt, the number-density rate (Khayyer, Gotoh & Shao 2009)
  CorrectedDivergence,  // -div u*/dt with the corrected divergence: exact for linear u on any set
};

struct PairVelocity {
  const Particles& P;
  const BodyForce& force;
  double dt;
  [[nodiscard]] double u(Index j) const {
    return P.kind[j] == Kind::Fluid ? P.u[j] : dt * force.fx(P.x[j]);
  }
  [[nodiscard]] double v(Index j) const {
    return P.kind[j] == Kind::Fluid ? P.v[j] : dt * force.fy(P.y[j]);
  }
};

// A pair weight of 1: every pair counts as it is.
struct UnitPairWeight {
  double operator()(std::int64_t) const { return 1.0; }
};

// Dn_i/Dt [1/s] over the pairs of i that `include(i, k)` accepts, each pair weighted by
// `weight(k)` (1 in the published HS; the adjoint cross-phase source weights pairs across an
// interface like the pressure gradient does, docs/method.md section 6).
template <class PairFilter, class PairWeight = UnitPairWeight>
double numberDensityRate(Index i, const SupportList& pairs, const Particles& P,
                         const PairVelocity& vel, PairFilter include, PairWeight weight = {}) {
  const double ui = vel.u(i), vi = vel.v(i);
  double s = 0.0;
  for (std::int64_t k = pairs.begin(i); k < pairs.end(i); ++k) {
    if (!include(i, k)) continue;
    const Index j = pairs.j[k];
    // r_ij . u_ij with r_ij = x_j - x_i = -(dx, dy)
    s -= weight(k) * P.V[j] * pairs.f[k] * (pairs.dx[k] * (vel.u(j) - ui) + pairs.dy[k] * (vel.v(j) - vi));
  }
  return s;
}

// The corrected velocity divergence [1/s] over the pairs of i that `include(i, k)` accepts:
//   div u_i = tr( L_i sum_j V_j grad_i W_ij (x) (u_j - u_i) ),
// exact for any linear velocity field on any particle set. The HS rate is its number-density
// counterpart only where the support is isotropic: under an anisotropic (but area-preserving)
// deformation of the particle lattice n changes, so Dn/Dt = 0 is not div u = 0 there
// (docs/method.md, "source").
template <class PairFilter, class PairWeight = UnitPairWeight>
double correctedDivergence(Index i, const SupportList& pairs, const Particles& P,
                           const PairVelocity& vel, double lxx, double lxy, double lyy,
                           PairFilter include, PairWeight weight = {}) {
  const double ui = vel.u(i), vi = vel.v(i);
  // T = sum V (u_j - u_i) (x) grad W, grad W = f (dx, dy); div = tr(L T) with L symmetric
  double txx = 0.0, txy = 0.0, tyx = 0.0, tyy = 0.0;
  for (std::int64_t k = pairs.begin(i); k < pairs.end(i); ++k) {
    if (!include(i, k)) continue;
    const Index j = pairs.j[k];
    const double c = weight(k) * P.V[j] * pairs.f[k];
    const double du = vel.u(j) - ui, dv = vel.v(j) - vi;
    txx += c * du * pairs.dx[k];
    txy += c * du * pairs.dy[k];
    tyx += c * dv * pairs.dx[k];
    tyy += c * dv * pairs.dy[k];
  }
  // div u = sum_a d u_a / d x_a = (T L)_xx + (T L)_yy with (T L)_ab = T_ac L_cb
  return txx * lxx + txy * lxy + tyx * lxy + tyy * lyy;
}

}  // namespace fipsph
