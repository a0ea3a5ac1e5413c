// What the observers of a run (references, diagnostics, probes, the run guard) may read: the
// particles and the geometry of the last step, read-only, and nothing that steps. Built from
// the stepper wherever an observer is called (the conversion is implicit on purpose: an
// observer's signature says it reads the state, the call site passes the stepper).
#pragma once

#include <cstdint>
#include <span>

#include "core/body_force.hpp"
#include "core/kernel.hpp"
#include "core/lattice_calibration.hpp"
#include "core/particles.hpp"
#include "core/support_list.hpp"

namespace fipsph {

class IsphStepper;

struct StateView {
  StateView(const IsphStepper& stepper);  // NOLINT(google-explicit-constructor)

  const Particles& particles;
  const SupportList& pairs;                   // support pairs at the last step's PPE positions
  std::span<const double> numberDensity;      // n_i of the last step (empty before the first)
  std::span<const std::uint8_t> freeSurface;  // free-surface flag of the last step
  const Kernel& kernel;
  const LatticeConstants& lattice;
  const BodyForce& bodyForce;
  double time = 0.0;    // [s]
  double nextDt = 0.0;  // the step the stepper will take next [s]
};

}  // namespace fipsph
