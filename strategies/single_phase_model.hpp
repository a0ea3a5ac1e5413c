// Single phase (docs/method.md section 11): only the liquid is simulated; the gas is void and the liquid
// surface is a free surface (p = 0). On a scene with several fluids the densest one is the
// liquid and the others are dropped, so the same scene file serves an ablation.
#pragma once

#include "strategies/continuum_model.hpp"

namespace fipsph {

class SinglePhaseModel final : public ContinuumModel {
 public:
  [[nodiscard]] std::string_view name() const override { return "single_phase"; }
  void checkScene(const Scene& scene) const override;
  void selectParticles(const Scene& scene, Particles& particles) const override;
};

}  // namespace fipsph
