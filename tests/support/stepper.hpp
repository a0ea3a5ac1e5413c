// Test helper: a stepper built as every run builds it (strategies/run_parts.hpp), with a hook
// to edit the generated particles (jitter, an initial stream) before the model sees them.
#pragma once

#include <utility>

#include "core/isph_stepper.hpp"
#include "strategies/run_parts.hpp"

namespace fipsph::testing {

template <class EditParticles>
IsphStepper makeStepper(const Scene& s, EditParticles edit) {
  return IsphStepper(s, buildRunParts(s, edit));
}

inline IsphStepper makeStepper(const Scene& s) {
  return makeStepper(s, [](Particles&) {});
}

}  // namespace fipsph::testing
