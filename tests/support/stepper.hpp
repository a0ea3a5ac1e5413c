// Test helper: a stepper built as every run builds it (strategies/run_parts.hpp), with a hook
// to edit the generated particles (jitter, an initial stream) before the model sees them.
#pragma once

#include <random>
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

// The operator tests' disordered particle set: every fluid particle moved off the lattice by up
// to 0.15 d in x and in y (uniform, from `seed`), the geometry rebuilt there.
inline IsphStepper disorderedStepper(const Scene& s, unsigned seed) {
  IsphStepper st = makeStepper(s, [&](Particles& P) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (Index i = 0; i < P.size(); ++i)
      if (P.kind[i] == Kind::Fluid) {
        P.x[i] += 0.15 * s.d * u(gen);
        P.y[i] += 0.15 * s.d * u(gen);
      }
  });
  st.refreshGeometry();
  return st;
}

}  // namespace fipsph::testing
