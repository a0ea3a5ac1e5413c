// Integral diagnostics written every step (docs/output.md): energies and their drift, volume
// error, momentum, speed. Cheap O(N) passes over arrays the step already has.
#pragma once

#include <array>
#include <cstdint>

#include "core/state_view.hpp"

namespace fipsph {

struct StepDiagnostics {
  double kinetic = 0.0;      // sum 1/2 m |u|^2 over fluid [J/m]
  double potential = 0.0;    // sum m Phi over fluid, Phi = -g.(x - x_ref) + 1/2 Omega^2 |x - c|^2 [J/m]
  double total = 0.0;        // [J/m]
  double energyDrift = 0.0;  // (E - E0) / |E0| [-]
  double volumeErrorMean = 0.0;  // <|n/n0 - 1|> over non-surface fluid [-]
  double volumeErrorMax = 0.0;   // max |n/n0 - 1| over non-surface fluid [-]
  double momentumX = 0.0, momentumY = 0.0;  // sum m u [kg m/s per m]
  double maxSpeed = 0.0;     // [m/s]
  std::int64_t scattered = 0;  // fluid particles detached from their phase (app/scattered.hpp)
  std::int64_t mixed = 0;      // fluid particles with more than half their kernel weight in another phase
  // scattered particles of each phase (fluids 0 .. kPhaseSlots-1 of the scene)
  static constexpr int kPhaseSlots = 4;
  std::array<std::int64_t, kPhaseSlots> scatteredByPhase{};
  std::array<double, kPhaseSlots> kineticByPhase{};  // [J/m]: where an energy gain goes
};

class Diagnostics {
 public:
  // Fixes the potential-energy datum (lowest fluid particle at the start) and E0.
  explicit Diagnostics(const StateView& state);
  [[nodiscard]] StepDiagnostics compute(const StateView& state) const;
  // Scattered and mixed particles (one pass over the support pairs) of this rank's own
  // particles (compute() reduces them over the ranks).
  static void countScatteredAndMixed(const StateView& state, StepDiagnostics& s);
  [[nodiscard]] double initialEnergy() const { return e0_; }

 private:
  double yRef_ = 0.0;  // [m]
  double e0_ = 0.0;    // [J/m]
};

}  // namespace fipsph
