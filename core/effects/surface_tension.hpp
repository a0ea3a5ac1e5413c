// Surface tension between two fluids (docs/method.md section 18), in one of two forms that
// share the curvature: a continuum surface force (Brackbill, Kothe & Zemach 1992; in SPH
// Morris 2000 and Adami, Hu & Adams 2010), or the Laplace jump sigma kappa that the pressure
// system carries across every link between the phases (core/laplace_jump.hpp):
//   c_j = 1 in the first fluid, 0 in the second (the colour); c~_i its Shepard average over the
//       fluid neighbours (it turns over two supports instead of one: smoother normals)
//   G_i = sum_j V_j (c~_j - c~_i) grad_i W_ij,  n_i = G_i / |G_i| where |G_i| h > eps
//   kappa_i = -div n_i over the neighbours with a normal, corrected by their moment matrix
//       M_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij (exact for a linear normal field on the
//       band's truncated support; the trace normalisation of Adami et al. where M_i is degenerate)
//   kappa~_i = the average of kappa over the band, weights |G_j| W_ij, repeated `passes`
//       times (one particle's curvature carries the lattice's noise in the normals)
//   force: a_i = 2 sigma kappa~_i G_i / (rho_1 + rho_2)
//   jump: kappa~ extended to every particle with a neighbour that has one (walls included),
//       the Shepard average of the neighbours' kappa~; no acceleration here
// The density scaling 2/(rho_1 + rho_2) (Brackbill et al.) gives both sides of the interface
// the same acceleration: the force per volume rho a integrates across the interface to about
// sigma kappa, the Laplace jump, and the light side is not driven 1000 times harder than the
// heavy one. Walls take no part (a wall neighbour has the colour of the particle it is next
// to: the fluids meet a wall at 90 degrees). The surface energy is not part of the energy E of
// the ledger; its work is booked as other effects.
#pragma once

#include <cstdint>
#include <vector>

#include "core/effects/effect.hpp"

namespace fipsph {

class SurfaceTension final : public Effect {
 public:
  enum class Form { Force, Jump };
  // sigma [N/m]; the two fluids' densities [kg/m^3]; the smoothing length h [m]; how many
  // times the curvature is averaged over the band.
  SurfaceTension(double sigma, double rhoFirst, double rhoSecond, double h, Form form = Form::Force,
                 int passes = 1);
  [[nodiscard]] std::string_view name() const override { return "surface_tension"; }
  [[nodiscard]] bool needsPairs() const override { return true; }
  void accumulate(const EffectContext& ctx, std::span<double> ax, std::span<double> ay) const override;
  // The capillary bound dt <= 0.25 sqrt(rho_mean h^3 / (2 pi sigma)) (Brackbill et al. 1992,
  // with the factor of Adami et al. 2010).
  [[nodiscard]] double timeStepLimit(double d, double courant) const override;
  [[nodiscard]] std::optional<PressureJump> pressureJump() const override;

  // A normal is reliable where |G| h exceeds this (Morris 2000).
  static constexpr double kReliableGradient = 0.01;
  // below this determinant of the moment matrix (1 on a full support) the divergence is
  // normalised by the trace only
  static constexpr double kMinMomentDet = 0.1;

 private:
  // the stages of accumulate(), each one loop over the particles
  void smoothColour(const EffectContext& ctx) const;
  void colourGradient(const EffectContext& ctx) const;
  void curvature(const EffectContext& ctx) const;
  void bandCurvature(const EffectContext& ctx) const;
  void addForce(const EffectContext& ctx, std::span<double> ax, std::span<double> ay) const;
  void extendCurvature(const EffectContext& ctx) const;

  double sigma_;            // [N/m]
  double accelerationScale_;  // 2 sigma / (rho_1 + rho_2) [m^3/s^2]
  double rhoMean_;          // [kg/m^3]
  double h_;                // [m]
  Form form_;
  int passes_;
  // per-step work arrays, sized once: the smoothed colour, its gradient, the unit normal, the
  // curvature, its band average, the extended curvature of the jump form, and where the
  // normal and the curvature exist
  mutable std::vector<double> smooth_, gx_, gy_, nx_, ny_;
  mutable std::vector<double> kappa_, kappaBand_, kappaJump_;
  mutable std::vector<std::uint8_t> reliable_, hasKappa_;
};

}  // namespace fipsph
