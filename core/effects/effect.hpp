// An effect is one non-pressure term of the momentum equation that a scene names (gravity,
// central force, viscosity, surface tension, or one added with registerEffect,
// core/effects/effect_registry.hpp). Each is one object with one loop; the predictor
// asks every effect in the scene's list to add its acceleration, so an effect the scene does
// not name is never built, never computed and allocates nothing.
#pragma once

#include <limits>
#include <optional>
#include <span>
#include <string_view>

#include "core/body_force.hpp"
#include "core/energy_ledger.hpp"
#include "core/kernel.hpp"
#include "core/lattice_calibration.hpp"
#include "core/particles.hpp"
#include "core/support_list.hpp"

namespace fipsph {

// A pressure jump across the interface between the two fluids that the pressure system itself
// carries (surface tension in its jump form, core/laplace_jump.hpp): p_first - p_second =
// sigma kappa across every link between the phases.
struct PressureJump {
  double sigma;                  // [N/m]
  std::span<const double> kappa; // the curvature at each particle, walls included [1/m]
};

struct EffectContext {
  const Particles& particles;  // at the start of the step
  const SupportList* pairs;    // at the start of the step; present only if an effect needs pairs
  const Kernel& kernel;
  const LatticeConstants& lattice;
};

class Effect {
 public:
  virtual ~Effect() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  // Does this effect read pair data at the start of the step?
  [[nodiscard]] virtual bool needsPairs() const { return false; }
  // Adds this effect's acceleration [m/s^2] to (ax, ay) for every fluid particle.
  virtual void accumulate(const EffectContext& ctx, std::span<double> ax,
                          std::span<double> ay) const = 0;
  // Adds this effect's conservative part to the scene's body force f(x) (gravity, the central
  // force): the wall-pressure extrapolation and the hydrostatic PPE terms use f, the predictor
  // uses accumulate(); both come from the same effect object. Default: not a body force.
  virtual void addConservativeForce(BodyForce& f) const { (void)f; }
  // Where the energy ledger books this effect's work (core/energy_ledger.hpp): a body force's
  // work is weighed against the potential energy its motion gains.
  [[nodiscard]] virtual LedgerStage ledgerStage() const { return LedgerStage::OtherEffects; }
  // An effect that acts as a pressure jump rather than an acceleration (accumulate() then adds
  // nothing): its strength this step, after accumulate(). Default: none.
  [[nodiscard]] virtual std::optional<PressureJump> pressureJump() const { return std::nullopt; }
  // The largest stable step this effect allows [s] (docs/method.md section 1, step 8).
  [[nodiscard]] virtual double timeStepLimit(double d, double courant) const {
    (void)d;
    (void)courant;
    return std::numeric_limits<double>::infinity();
  }
};

}  // namespace fipsph
