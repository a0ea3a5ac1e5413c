// Laminar viscosity with the calibrated Morris Laplacian (Morris, Fox & Zhu 1997):
//   a_i = (1/rho_i) sum_j c_K V_j K(r_ij) mu_ij (u_j - u_i),  mu_ij = 2 mu_i mu_j / (mu_i + mu_j)
// Pairwise antisymmetric (m_i a_i = -m_j a_j per pair), so it conserves linear momentum. Walls
// and dummies are at rest (no-slip). The harmonic mean of mu across an interface is the usual
// multiphase choice (Hu & Adams 2006); whether phases couple at all is the scene's
// effects.viscosity.phases (within: own phase only).
#pragma once

#include <vector>

#include "core/effects/effect.hpp"

namespace fipsph {

class Viscosity final : public Effect {
 public:
  // mu per phase [Pa s], rho per phase [kg/m^3] (for the dt cap 0.125 d^2 / nu_max), and the
  // lattice factor c_K of the Morris Laplacian (whatever Laplacian the PPE uses);
  // acrossPhases: a particle's sum runs over every fluid (false: its own phase only).
  Viscosity(std::vector<double> muPerPhase, std::vector<double> rhoPerPhase, double cKMorris,
            bool acrossPhases);
  [[nodiscard]] std::string_view name() const override { return "viscosity"; }
  [[nodiscard]] LedgerStage ledgerStage() const override { return LedgerStage::Viscosity; }
  [[nodiscard]] bool needsPairs() const override { return true; }
  void accumulate(const EffectContext& ctx, std::span<double> ax,
                  std::span<double> ay) const override;
  [[nodiscard]] double timeStepLimit(double d, double courant) const override;

 private:
  std::vector<double> mu_;
  double cK_;          // [-]
  double nuMax_ = 0.0;  // [m^2/s]
  bool acrossPhases_;
};

}  // namespace fipsph
