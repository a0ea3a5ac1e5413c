// Laminar viscosity with the calibrated Morris Laplacian (Morris, Fox & Zhu 1997):
//   a_i = (1/rho_i) sum_j c_K V_j K(r_ij) mu_ij (u_j - u_i),  mu_ij = 2 mu_i mu_j / (mu_i + mu_j)
// Pairwise antisymmetric (m_i a_i = -m_j a_j per pair), so it conserves linear momentum. Walls
// and dummies are at rest (no-slip), except on a free-slip side (walls[i].free_slip): there the
// wall particle mirrors the velocity of the fluid particle i it meets, its normal component
// reversed and its tangential one kept, so that the pair damps only the normal velocity and the
// wall exerts no shear stress (the mirror-ghost free-slip condition). A wall particle belongs to
// the first tank with a free-slip side whose rows it lies in (outside its inner faces, within
// its rows' depth); one in a corner next to a no-slip side of that tank is no-slip, and one in
// no such tank's rows is no-slip. The harmonic mean of mu across an interface is the usual
// multiphase choice (Hu & Adams 2006); whether phases couple at all is the scene's
// effects.viscosity.phases (within: own phase only).
#pragma once

#include <vector>

#include "core/effects/effect.hpp"
#include "core/scene/scene.hpp"

namespace fipsph {

// A tank with a free-slip side: its inner faces, the depth of its wall rows, and which sides
// slip (the others, where the tank has them, are no-slip).
struct SlipWall {
  Point min, max;       // inner faces [m]
  double reach = 0.0;   // depth of the wall rows behind a face [m]
  bool left = false, right = false, bottom = false, top = false;
};

class Viscosity final : public Effect {
 public:
  // mu per phase [Pa s], rho per phase [kg/m^3] (for the dt cap 0.125 d^2 / nu_max), and the
  // lattice factor c_K of the Morris Laplacian (whatever Laplacian the PPE uses);
  // acrossPhases: a particle's sum runs over every fluid (false: its own phase only).
  Viscosity(std::vector<double> muPerPhase, std::vector<double> rhoPerPhase, double cKMorris,
            bool acrossPhases, std::vector<SlipWall> slipWalls = {});
  [[nodiscard]] std::string_view name() const override { return "viscosity"; }
  [[nodiscard]] LedgerStage ledgerStage() const override { return LedgerStage::Viscosity; }
  [[nodiscard]] bool needsPairs() const override { return true; }
  void accumulate(const EffectContext& ctx, std::span<double> ax,
                  std::span<double> ay) const override;
  [[nodiscard]] double timeStepLimit(double d, double courant) const override;

 private:
  // the velocity a wall or dummy particle at (x, y) shows a fluid particle moving at (u, v) [m/s]
  void wallVelocity(double x, double y, double u, double v, double& uw, double& vw) const;

  std::vector<double> mu_;
  std::vector<SlipWall> slipWalls_;
  double cK_;          // [-]
  double nuMax_ = 0.0;  // [m^2/s]
  bool acrossPhases_;
};

}  // namespace fipsph
