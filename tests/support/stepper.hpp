// Test helper: the sequence particles -> interface model -> particle selection -> pressure
// solver -> stepper, with a hook to edit the generated particles (jitter, an initial stream)
// before the stepper takes them.
#pragma once

#include <utility>

#include "core/isph_stepper.hpp"
#include "core/particle_generation.hpp"
#include "strategies/registry.hpp"

namespace fipsph::testing {

template <class EditParticles>
IsphStepper makeStepper(const Scene& s, EditParticles edit) {
  const Kernel k(s.scheme.kernel, s.scheme.hOverD * s.d);
  Particles P = generateParticles(s, k.supportRadius());
  edit(P);
  auto model = makeInterfaceModel(s);
  model->selectParticles(s, P);
  return IsphStepper(s, std::move(P), std::move(model), makePressureSolver(s.solver));
}

inline IsphStepper makeStepper(const Scene& s) {
  return makeStepper(s, [](Particles&) {});
}

}  // namespace fipsph::testing
