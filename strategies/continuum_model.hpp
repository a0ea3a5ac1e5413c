// The treatments in which every neighbour enters every operator directly (docs/method.md section 11,
// 2.2): single phase (one fluid; any other phase is void) and plain multiphase (all phases one
// continuum, harmonic-mean 1/rho links). They share the whole discretisation; the subclasses
// differ only in which scenes they accept and which particles they simulate.
#pragma once

#include <cmath>
#include <memory>
#include <vector>

#include "core/gradient_correction.hpp"
#include "core/interface_model.hpp"
#include "strategies/cross_phase_source.hpp"
#include "strategies/pair_coefficients.hpp"
#include "strategies/pressure_system_assembly.hpp"

namespace fipsph {

// The options of the continuum treatments; the member initialisers are the defaults (the
// conventional scheme). Plain multiphase reads them from interface.options; single phase has
// one fluid and keeps them.
struct ContinuumOptions {
  InterfaceCoefficient interfaceCoefficient = InterfaceCoefficient::Harmonic;
  CrossPhaseSource source = CrossPhaseSource::NumberDensity;
};

class ContinuumModel : public InterfaceModel {
 public:
  explicit ContinuumModel(ContinuumOptions options = {}) : options_(options) {}
  void prepare(const StepContext& ctx) override;
  void assemblePressureSystem(const StepContext& ctx, PressureSystem& system) override;
  // (grad p)_i = rho_i sum_j V_j (1/rho)_ij (p_j - p_i) L_i grad W_ij: within one fluid the
  // plain corrected gradient; across an interface the same harmonic 1/rho as the PPE link, so
  // that the momentum update and the PPE see one operator.
  void pressureGradient(const StepContext& ctx, std::span<const double> solution,
                        std::span<double> gradX, std::span<double> gradY) override;
  bool pressureGradientTerms(const StepContext& ctx, PressureGradientTerms& terms) override;
  [[nodiscard]] bool writesPressureGradientTerms() const override { return true; }
  void smoothedDensity(const StepContext& ctx, std::span<double> rhoAvg) const override;
  [[nodiscard]] ModelReport report() const override;

 protected:
  // Inverse density of the link i-j: the harmonic mean across phases (walls and dummies
  // adopt the row particle's fluid), or with interface_aware the series mean at the estimated
  // interface position (pair_coefficients.hpp).
  [[nodiscard]] double linkInverseDensity(const StepContext& ctx, Index i, Index j) const {
    return options_.interfaceCoefficient == InterfaceCoefficient::InterfaceAware
               ? seriesInverseDensity(ctx.particles, ctx.phi, i, j)
               : inverseDensity(ctx.particles, i, j);
  }

  ContinuumOptions options_;
  CorrectionMatrices L_;
  PressureSystemAssembler assembler_;
  std::int64_t interfaceParticles_ = 0;
};

}  // namespace fipsph
